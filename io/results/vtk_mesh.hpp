#pragma once
// Meshes (before any run) as VTK XML unstructured grids that ParaView opens directly:
// binary, zlib-compressed, written through vtkXMLUnstructuredGridWriter.
//  - shell: VTK_QUAD cells, cell vector `fibre` (0 deg material direction, unit), and one
//    unsigned-char point array per node set, named after the set, 1 on its nodes, 0 elsewhere;
//  - volume: VTK_TETRA cells.
#include "core/mesh.hpp"

#include <filesystem>

namespace si::io {

/// Throws std::runtime_error when the file cannot be written.
void write_shell_mesh_vtu(const std::filesystem::path& path, const ShellMesh& mesh);
void write_volume_mesh_vtu(const std::filesystem::path& path, const VolumeMesh& mesh);

} // namespace si::io
