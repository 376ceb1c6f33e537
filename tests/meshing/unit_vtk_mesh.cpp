// The mesh writers: what ParaView reads back is what was meshed.
#include "io/results/vtk_mesh.hpp"
#include "meshing/projectile.hpp"
#include "meshing/targets.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(SI_BINARY_DIR) / "test_output" / "meshing";
  std::filesystem::create_directories(dir);
  return dir / name;
}

vtkSmartPointer<vtkUnstructuredGrid> read_back(const std::filesystem::path& p) {
  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName(p.string().c_str());
  r->Update();
  return r->GetOutput();
}

/// Same points (bitwise: binary doubles) and the same cells of one type as the mesh.
template <class Mesh, std::size_t N>
void expect_same_mesh(vtkUnstructuredGrid* ug, const Mesh& m,
                      const std::vector<std::array<int, N>>& conn, int type) {
  ASSERT_EQ(ug->GetNumberOfPoints(), static_cast<vtkIdType>(m.num_nodes()));
  ASSERT_EQ(ug->GetNumberOfCells(), static_cast<vtkIdType>(conn.size()));
  for (vtkIdType i = 0; i < ug->GetNumberOfPoints(); ++i) {
    double p[3];
    ug->GetPoint(i, p);
    ASSERT_EQ(p[0], m.x[i]);
    ASSERT_EQ(p[1], m.y[i]);
    ASSERT_EQ(p[2], m.z[i]);
  }
  for (vtkIdType e = 0; e < ug->GetNumberOfCells(); ++e) {
    ASSERT_EQ(ug->GetCellType(e), type);
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    ug->GetCellPoints(e, n, ids);
    ASSERT_EQ(n, static_cast<vtkIdType>(N));
    for (std::size_t k = 0; k < N; ++k) ASSERT_EQ(ids[k], conn[e][k]);
  }
}

TEST(VtkMesh, ShellRoundTripWithFibreAndNodeSets) {
  si::TargetConfig c;
  c.kind = si::TargetKind::half_ring;
  c.circumferential_elements = 24;
  c.axial_elements = 5;
  const auto m = si::meshing::make_half_ring(c);
  const auto path = scratch("ring.vtu");
  si::io::write_shell_mesh_vtu(path, m);
  const auto ug = read_back(path);
  expect_same_mesh(ug, m, m.quads, VTK_QUAD);
  vtkDataArray* fibre = ug->GetCellData()->GetVectors();
  ASSERT_NE(fibre, nullptr);
  EXPECT_STREQ(fibre->GetName(), "fibre");
  ASSERT_EQ(fibre->GetNumberOfComponents(), 3);
  for (vtkIdType e = 0; e < fibre->GetNumberOfTuples(); ++e)
    for (int d = 0; d < 3; ++d) ASSERT_EQ(fibre->GetComponent(e, d), m.fibre[e][d]);
  ASSERT_FALSE(m.node_sets.empty());
  for (const auto& s : m.node_sets) {
    vtkDataArray* mask = ug->GetPointData()->GetArray(s.name.c_str());
    ASSERT_NE(mask, nullptr) << s.name;
    std::size_t ones = 0;
    for (vtkIdType i = 0; i < mask->GetNumberOfTuples(); ++i) ones += mask->GetTuple1(i) == 1.0;
    EXPECT_EQ(ones, s.nodes.size()) << s.name;
    for (int i : s.nodes) EXPECT_EQ(mask->GetTuple1(i), 1.0) << s.name;
  }
}

TEST(VtkMesh, VolumeRoundTrip) {
  si::ProjectileConfig p;
  const auto m = si::meshing::make_projectile(p, 0.01);
  const auto path = scratch("projectile.vtu");
  si::io::write_volume_mesh_vtu(path, m);
  const auto ug = read_back(path);
  expect_same_mesh(ug, m, m.tets, VTK_TETRA);
}

TEST(VtkMesh, UnwritablePathThrows) {
  si::TargetConfig c;
  c.elements_per_side = 2;
  const auto m = si::meshing::make_plate(c);
  EXPECT_THROW(si::io::write_shell_mesh_vtu("/nonexistent_dir/x/plate.vtu", m), std::runtime_error);
}

} // namespace
