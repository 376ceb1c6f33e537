#include "io/results/vtk_mesh.hpp"

#include <fmt/core.h>
#include <stdexcept>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace si::io {
namespace {

template <class Mesh>
vtkSmartPointer<vtkPoints> points_of(const Mesh& m) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m.num_nodes()));
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    pts->SetPoint(static_cast<vtkIdType>(i), m.x[i], m.y[i], m.z[i]);
  return pts;
}

/// Fixed-size cells (quads, tets) of one VTK type.
template <std::size_t N>
void set_cells(vtkUnstructuredGrid* ug, const std::vector<std::array<int, N>>& conn, int vtk_type) {
  vtkNew<vtkIdTypeArray> offsets, ids;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(conn.size() + 1));
  ids->SetNumberOfValues(static_cast<vtkIdType>(N * conn.size()));
  for (std::size_t e = 0; e <= conn.size(); ++e)
    offsets->SetValue(static_cast<vtkIdType>(e), static_cast<vtkIdType>(N * e));
  for (std::size_t e = 0; e < conn.size(); ++e)
    for (std::size_t k = 0; k < N; ++k)
      ids->SetValue(static_cast<vtkIdType>(N * e + k), conn[e][k]);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, ids);
  ug->SetCells(vtk_type, cells);
}

void write(const std::filesystem::path& path, vtkUnstructuredGrid* ug) {
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.string().c_str());
  w->SetInputData(ug);
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  // Write() reports success for some I/O failures; the error code does not.
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
}

} // namespace

void write_shell_mesh_vtu(const std::filesystem::path& path, const ShellMesh& m) {
  vtkNew<vtkUnstructuredGrid> ug;
  ug->SetPoints(points_of(m));
  set_cells(ug, m.quads, VTK_QUAD);
  if (m.fibre.size() == m.quads.size()) {
    vtkNew<vtkDoubleArray> fibre;
    fibre->SetName("fibre");
    fibre->SetNumberOfComponents(3);
    fibre->SetNumberOfTuples(static_cast<vtkIdType>(m.fibre.size()));
    for (std::size_t e = 0; e < m.fibre.size(); ++e)
      fibre->SetTypedTuple(static_cast<vtkIdType>(e), m.fibre[e].data());
    ug->GetCellData()->SetVectors(fibre);
  }
  for (const auto& s : m.node_sets) {
    vtkNew<vtkUnsignedCharArray> mask;
    mask->SetName(s.name.c_str());
    mask->SetNumberOfValues(static_cast<vtkIdType>(m.num_nodes()));
    mask->Fill(0);
    for (int i : s.nodes) {
      if (i < 0 || static_cast<std::size_t>(i) >= m.num_nodes())
        throw std::runtime_error(
            fmt::format("node set '{}' refers to node {} of {}", s.name, i, m.num_nodes()));
      mask->SetValue(i, 1);
    }
    ug->GetPointData()->AddArray(mask);
  }
  write(path, ug);
}

void write_volume_mesh_vtu(const std::filesystem::path& path, const VolumeMesh& m) {
  vtkNew<vtkUnstructuredGrid> ug;
  ug->SetPoints(points_of(m));
  set_cells(ug, m.tets, VTK_TETRA);
  write(path, ug);
}

} // namespace si::io
