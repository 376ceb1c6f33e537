// Projectile tet mesh and the cell volume fractions it gives a structured grid.
#include "core/error.hpp"
#include "meshing/projectile.hpp"
#include "meshing/quality.hpp"
#include "support_meshing.hpp"

#include <chrono>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <numbers>
#include <omp.h>

namespace {

constexpr double pi = std::numbers::pi;

using namespace si::meshing::test;

TEST(Projectile, CylinderGeometryAndQuality) {
  si::ProjectileConfig p;
  p.standoff_m = 0.002;
  p.aim_point_m = {0.01, -0.02};
  const auto m = si::meshing::make_projectile(p, 0.005);
  ASSERT_GT(m.num_elements(), 1000u);
  const double r = 0.035, l = 0.127;
  double zmin = 1e9, zmax = -1e9, rmax = 0;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    zmin = std::min(zmin, m.z[i]);
    zmax = std::max(zmax, m.z[i]);
    rmax = std::max(rmax, std::hypot(m.x[i] - 0.01, m.y[i] + 0.02));
  }
  EXPECT_NEAR(zmin, 0.002, 1e-12); // nose at the standoff
  EXPECT_NEAR(zmax, 0.002 + l, 1e-12);
  EXPECT_NEAR(rmax, r, 1e-9);
  const auto q = si::meshing::volume_quality(m);
  EXPECT_EQ(q.elements, m.num_elements());
  EXPECT_FALSE(q.all_quads);
  EXPECT_GT(q.min_scaled_jacobian, 0.05); // no slivers, all positive
  // Gmsh aims at edges of the requested size; Delaunay tets still have some longer edges.
  EXPECT_GT(q.min_size_m, 0.2 * 0.005);
  EXPECT_LT(q.max_size_m, 3.0 * 0.005);
  std::printf("projectile h = 5 mm: %zu tets, edges %.2f-%.2f mm, min scaled Jacobian %.3f\n",
              q.elements, 1e3 * q.min_size_m, 1e3 * q.max_size_m, q.min_scaled_jacobian);
  // The tets fill the inscribed faceted cylinder: slightly less than pi r^2 l, by the polygon
  // deficit (about (2 pi / n)^2 / 6 for n boundary segments of ~5 mm: 0.3 %).
  const double v = si::meshing::mesh_volume(m);
  const double exact = pi * r * r * l;
  EXPECT_LT(v, exact);
  EXPECT_GT(v / exact, 0.99);
}

TEST(Projectile, Reproducible) {
  // Same input, same mesh, call after call (Gmsh state is global: nothing may leak between).
  si::ProjectileConfig p;
  const auto a = si::meshing::make_projectile(p, 0.01);
  const auto b = si::meshing::make_projectile(p, 0.01);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.tets, b.tets);
}

TEST(Projectile, RejectsBadSizes) {
  si::ProjectileConfig p;
  EXPECT_THROW(si::meshing::make_projectile(p, 0.0), si::InputError);
  EXPECT_THROW(si::meshing::make_projectile(p, 1e-5), si::InputError);
  p.length_m = -1;
  EXPECT_THROW(si::meshing::make_projectile(p, 0.005), si::InputError);
}

// Grid-independent analytic check: the corner tet x + y + z <= 1 in the unit cube fills 1/6 of
// it, and the number of s^3 centre samples inside it is known in closed form.
TEST(VolumeFraction, CornerTetInUnitCellMatchesClosedFormCount) {
  si::VolumeMesh t;
  t.x = {0, 1, 0, 0};
  t.y = {0, 0, 1, 0};
  t.z = {0, 0, 0, 1};
  t.tets = {{0, 1, 2, 3}};
  si::GridSpec g;
  g.cells = {1, 1, 1};
  g.spacing = {1, 1, 1};
  for (int s : {2, 4, 8, 16, 32}) {
    const auto f = si::meshing::cell_volume_fractions(t, g, s);
    ASSERT_EQ(f.size(), 1u);
    // Samples (i + j + k + 3/2) / s <= 1, i.e. i + j + k <= s - 2: C(s + 1, 3) of them, so the
    // fraction is 1/6 - 1/(6 s^2): second order in 1/s, exactly.
    const double expected = 1.0 / 6.0 - 1.0 / (6.0 * s * s);
    EXPECT_NEAR(f[0], expected, 1e-15) << s;
  }
}

TEST(VolumeFraction, CellsInsideOutsideAndBounds) {
  si::ProjectileConfig p;
  const auto& m = projectile_mesh(0.005);
  const auto g = grid_around(p, 0.005);
  const auto f = si::meshing::cell_volume_fractions(m, g, 4);
  ASSERT_EQ(f.size(), g.num_cells());
  for (double v : f) ASSERT_TRUE(v >= 0.0 && v <= 1.0 + 1e-12);
  // A cell on the axis at mid-length is full; a corner cell of the grid is empty.
  const int i = static_cast<int>((0.0 - g.origin[0]) / g.spacing[0]);
  const int j = static_cast<int>((0.0 - g.origin[1]) / g.spacing[1]);
  const int k = static_cast<int>((0.002 + 0.0635 - g.origin[2]) / g.spacing[2]);
  EXPECT_DOUBLE_EQ(f[g.index(i, j, k)], 1.0);
  EXPECT_DOUBLE_EQ(f[g.index(0, 0, 0)], 0.0);
}

TEST(VolumeFraction, IntegralWithinHalfPercentAt14CellsPerDiameter) {
  // 14 cells per diameter, tets of the cell size (the Euler set-up's default); the mesh-size
  // study is verification_volume_fraction.cpp.
  si::ProjectileConfig p;
  const double r = 0.035, l = 0.127, exact = pi * r * r * l;
  const double h = p.diameter_m / 14;
  const auto g = grid_around(p, h);
  const auto& m = projectile_mesh(h);
  const double vmesh = si::meshing::mesh_volume(m);
  // The inscribed faceted cylinder: below pi r^2 l, by well under the 0.5 % budget.
  EXPECT_LT(vmesh, exact);
  EXPECT_GT(vmesh / exact, 1 - 3e-3);
  double err_prev = 1e9;
  for (int s : {1, 2, 4, 8}) {
    const double v = grid_integral(si::meshing::cell_volume_fractions(m, g, s), g);
    const double err_mesh = std::abs(v - vmesh) / vmesh;
    std::printf("samples %d^3: integral/(pi r^2 l) - 1 = %+.3e, vs mesh %.3e\n", s, v / exact - 1,
                err_mesh);
    if (s >= 4) {
      EXPECT_NEAR(v / exact, 1.0, 5e-3) << s;
    }
    EXPECT_LT(err_mesh, err_prev) << s; // sampling converges to the tet mesh's volume
    err_prev = err_mesh;
  }
}

TEST(VolumeFraction, ThreadCountIndependentAndFast) {
  const auto& m = projectile_mesh(0.005);
  // 10^6 cells of 1.3 mm around and beyond the projectile.
  si::GridSpec g;
  g.cells = {100, 100, 100};
  g.spacing = {0.0013, 0.0013, 0.0013};
  g.origin = {-0.065, -0.065, -0.0};
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto t0 = std::chrono::steady_clock::now();
  const auto f1 = si::meshing::cell_volume_fractions(m, g, 4);
  const auto t1 = std::chrono::steady_clock::now();
  omp_set_num_threads(2);
  const auto f2 = si::meshing::cell_volume_fractions(m, g, 4);
  omp_set_num_threads(before);
  const double secs = std::chrono::duration<double>(t1 - t0).count();
  std::printf("10^6 cells, 64 samples each, 1 thread: %.3f s\n", secs);
  EXPECT_EQ(f1, f2); // bitwise
  EXPECT_LT(secs, 10.0);
  EXPECT_NEAR(grid_integral(f1, g) / si::meshing::mesh_volume(m), 1.0, 2e-3);
}

} // namespace
