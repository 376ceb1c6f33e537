#pragma once
// The edge springs of a target as the shell solver places them (solver/shell/shell_springs.cpp,
// ShellSolver::add_springs): per boundary node, one spring per in-plane edge normal (normals
// within 30 deg merged) or three along x, y, z; per-node values scaled on symmetry planes, or
// from the clamp friction model. The exporter writes them as discrete elements.
#include "core/case.hpp"
#include "core/mesh.hpp"

#include <array>
#include <vector>

namespace si::keyword {

struct GroundSpring {
  int node = 0;                       ///< 0-based node of the mesh
  std::array<double, 3> dir{0, 0, 0}; ///< unit direction
  double k = 0, fy = 0;               ///< N/m, N
};

/// The springs on the mesh's edge_all nodes. InputError as the solver raises it (an interior
/// node, bad spring values).
std::vector<GroundSpring> ground_springs(const ShellMesh& mesh, std::array<bool, 2> planes,
                                         const SpringConfig& cfg);

} // namespace si::keyword
