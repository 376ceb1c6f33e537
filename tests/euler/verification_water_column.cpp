// 1-D water column on a rigid wall (verification.md): the wall pressure during the plateau must
// be rho0 (c0 + k V) V within 3 % (polynomial EOS built from the linear Hugoniot c0, k).
#include "euler/euler_solver.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace si::euler;

namespace {
struct ColumnResult {
  double plateau_Pa, mass_error;
};

ColumnResult water_column(double h, double velocity) {
  const double rho0 = 1000, c0 = 1483, k = 2.0;
  const double gap = 0.002, length = 0.1;
  si::GridSpec g;
  g.cells = {1, 1, static_cast<int>(std::lround(0.2 / h))};
  g.spacing = {h, h, h};
  const MaterialModel water = hugoniot_material("water", rho0, c0, k);
  std::array<FaceBc, 6> bc{FaceBc::wall, FaceBc::wall, FaceBc::wall,
                           FaceBc::wall, FaceBc::wall, FaceBc::outflow};
  EulerSolver s(g, {water, void_material()}, bc);
  const auto frac = cylinder_fractions(g, 0, 0, 10.0, gap, gap + length, 8);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (frac[c] > 0) s.set_material(c, 0, frac[c], rho0, 0.0);
  s.fill_void();
  s.set_velocity_where_mass(0, 0, -velocity);
  s.initialise();
  const double m0 = s.total_mass(0);
  // Plateau window: after the contact (gap / V) and the wall cell's shock transit, before the
  // release from the free end returns (about L / Us + L / c behind the shock).
  const double t_hit = gap / velocity;
  const double t0 = t_hit + 15e-6, t1 = t_hit + 90e-6;
  double sum = 0, wsum = 0;
  while (s.time() < t1) {
    s.step();
    if (s.time() > t0) {
      sum += (s.pressure()[0] + s.viscosity()[0]) * s.last_dt();
      wsum += s.last_dt();
    }
  }
  return {sum / wsum, std::abs(s.total_mass(0) - m0) / m0};
}
} // namespace

TEST(WaterColumn, WallPressureMatchesHugoniot) {
  const double V = 117.0;
  const double expected = 1000.0 * (1483.0 + 2.0 * V) * V; // 200.9 MPa
  EXPECT_NEAR(expected, 200.9e6, 0.1e6);
  for (double h : {1e-3, 0.5e-3}) {
    const ColumnResult r = water_column(h, V);
    std::printf("water column h=%.1f mm: wall pressure %.2f MPa (expected %.2f, %+.2f %%)\n",
                h * 1e3, r.plateau_Pa / 1e6, expected / 1e6, 100 * (r.plateau_Pa / expected - 1));
    EXPECT_NEAR(r.plateau_Pa, expected, 0.03 * expected);
    EXPECT_LT(r.mass_error, 1e-12);
  }
}
