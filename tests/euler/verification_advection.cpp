// Translating gelatin sphere (verification.md): the interface stays within about 2 cells of the
// exact (moved) sphere, mass is exact, the shape error is reported.
#include "euler/euler_solver.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace si::euler;

TEST(Advection, SphereInterfaceStaysSharp) {
  si::GridSpec g;
  const double h = 0.002;
  g.cells = {48, 24, 24};
  g.spacing = {h, h, h};
  const MaterialModel gel = hugoniot_material("gelatin", 950, 1483, 2.0);
  std::array<FaceBc, 6> bc;
  bc.fill(FaceBc::outflow);
  EulerSolver s(g, {gel, void_material()}, bc);
  const double R = 7 * h;
  const std::array<double, 3> c0{12 * h, 12 * h, 12 * h};
  const auto f = sphere_fractions(g, c0, R, 6);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (f[c] > 0) s.set_material(c, 0, f[c], 950, 0.0);
  s.fill_void();
  const double V = 100.0;
  s.set_velocity_where_mass(V, 0, 0);
  s.initialise();
  const double m0 = s.total_mass(0);
  const double t_end = 20 * h / V; // 20 cells of travel
  while (s.time() < t_end) s.step(t_end - s.time());
  EXPECT_NEAR(s.total_mass(0), m0, 1e-12 * m0);
  const std::array<double, 3> c1{c0[0] + V * s.time(), c0[1], c0[2]};
  const auto exact = sphere_fractions(g, c1, R, 6);
  double worst = 0, l1 = 0, vol = 0;
  int mixed = 0;
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) {
        const std::size_t c = g.index(i, j, k);
        const double a = s.volume(0)[c] / s.cell_volume();
        l1 += std::abs(a - exact[c]);
        vol += exact[c];
        if (a > 0.01 && a < 0.99) {
          ++mixed;
          const double dx = (i + 0.5) * h - c1[0], dy = (j + 0.5) * h - c1[1],
                       dz = (k + 0.5) * h - c1[2];
          worst = std::max(worst, std::abs(std::sqrt(dx * dx + dy * dy + dz * dz) - R) / h);
        }
      }
  std::printf("advected sphere: %d mixed cells, farthest %.2f cells from the exact surface, "
              "shape error (L1 of fraction / volume) %.3f\n",
              mixed, worst, l1 / vol);
  EXPECT_LT(worst, 2.0 + 0.87); // 2 cells plus the half-diagonal of the cell centre
  EXPECT_LT(l1 / vol, 0.15);
}
