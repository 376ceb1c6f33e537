// Coupling invariants on small grids: momentum of the coupled system, equal and opposite
// exchange, eroded elements, point layout.
#include "support_coupling.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace si::coupling::test {
namespace {

double norm(const std::array<double, 3>& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

RigParams free_flying() {
  RigParams p;
  p.half_width_m = 0.06;
  p.below_m = 0.03;
  p.above_m = 0.07;
  p.plate_elements = 8; // 15 mm elements: two points per cell... auto gives 3 per edge
  p.half_width_m = 0.06;
  p.plate_thickness_m = 0.004;
  p.plate_density = 2700, p.plate_E = 7e10; // light aluminium plate, free
  p.fixed_edges = false;
  p.sphere = true;
  p.radius_m = 0.02;
  p.standoff_m = 0.003;
  return p;
}

TEST(Coupling, MomentumOfTheFreeFlyingSystemIsConserved) {
  Rig s = make_rig(free_flying());
  const auto p0 = s.stepper->momentum();
  auto shell_pz = [&] {
    double pz = 0;
    for (std::size_t n = 0; n < s.shell->num_nodes(); ++n)
      pz += s.shell->mass()[n] * s.shell->state().vz()[n];
    return pz;
  };
  const double ps0 = shell_pz();
  const auto& T = s.stepper->coupling().totals();
  double max_err = 0, max_shell_err = 0;
  for (int c = 0; c < 150; ++c) {
    s.stepper->step();
    const auto p = s.stepper->momentum();
    const std::array<double, 3> d{p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
    max_err = std::max(max_err, norm(d) / norm(p0));
    // The shell took exactly the impulse handed to it (the part still in fext_ excluded).
    const double taken = T.impulse_on_shell_N_s[2] - s.stepper->coupling().in_fext_impulse()[2];
    max_shell_err = std::max(max_shell_err, std::abs(shell_pz() - ps0 - taken) / norm(p0));
  }
  // The plate took a real share of the momentum (the check is not vacuous) ...
  EXPECT_LT(shell_pz(), -0.05 * norm(p0)) << "plate momentum " << shell_pz();
  // ... the shell's side balances to round-off ...
  EXPECT_LT(max_shell_err, 1e-14);
  // ... and the whole system to the Euler solver's own momentum round-off during an impact
  // (measured 3.1e-10 after 150 cycles; the exchange itself is exact, see the next test).
  EXPECT_LT(max_err, 1e-9);
  RecordProperty("max_rel_momentum_error", std::to_string(max_err));
}

TEST(Coupling, ImpulsesOnFluidAndShellAreEqualAndOpposite) {
  Rig s = make_rig(free_flying());
  for (int c = 0; c < 80; ++c) s.stepper->step();
  const auto& T = s.stepper->coupling().totals();
  const auto pend = s.stepper->coupling().in_fext_impulse();
  const double jf = norm(T.impulse_on_fluid_N_s);
  ASSERT_GT(jf, 0.01 * s.projectile_mass * 100);
  // impulse_on_shell includes what was handed over in the last cycle (still in fext_).
  std::array<double, 3> sum{};
  for (int k = 0; k < 3; ++k) sum[k] = T.impulse_on_fluid_N_s[k] + T.impulse_on_shell_N_s[k];
  EXPECT_LT(norm(sum) / jf, 1e-13);
  EXPECT_GT(norm(pend), 0.0);
}

TEST(Coupling, ErodedElementsDoNotCouple) {
  RigParams p = free_flying();
  Rig s = make_rig(p);
  for (std::size_t e = 0; e < s.shell->num_elements(); ++e) s.shell->erode_element(e);
  for (int c = 0; c < 60; ++c) s.stepper->step();
  EXPECT_EQ(s.stepper->coupling().active_points(), 0u);
  EXPECT_EQ(norm(s.stepper->coupling().totals().impulse_on_fluid_N_s), 0.0);
  // The gelatin went on at its speed through the plate plane.
  const auto pe = s.euler->momentum();
  EXPECT_NEAR(pe[2] / (s.projectile_mass * -100.0), 1.0, 1e-6);
}

TEST(Coupling, AutomaticPointsAreAtMostHalfACellApart) {
  RigParams p = free_flying(); // 15 mm elements, 10 mm cells
  Rig s = make_rig(p);
  EXPECT_EQ(s.stepper->coupling().points_per_edge(), 3);
  EXPECT_EQ(s.stepper->coupling().num_points(), 8u * 8u * 9u);
  p.coupling.points_per_edge = 2;
  Rig s2 = make_rig(p);
  EXPECT_EQ(s2.stepper->coupling().num_points(), 8u * 8u * 4u);
}

TEST(Coupling, RejectsBadOptions) {
  RigParams p = free_flying();
  p.coupling.vf_threshold = 1.5;
  EXPECT_ANY_THROW(make_rig(p));
}

} // namespace
} // namespace si::coupling::test

namespace si::coupling::test {
namespace {

/// Gelatin in cells whose centre lies more than t/2 + 2h behind the deformed plate (the plate's z
/// at the cell's column from the nearest node of the structured mesh): the driver's leak measure.
double mass_behind_plate(const Rig& s, const RigParams& p) {
  const GridSpec& g = s.euler->grid();
  const double h = g.spacing[0], w = p.half_width_m;
  const int n = p.plate_elements;
  const auto m = s.euler->mass(0);
  double behind = 0;
  for (int j = 0; j < g.cells[1]; ++j)
    for (int i = 0; i < g.cells[0]; ++i) {
      const double x = g.origin[0] + (i + 0.5) * h, y = g.origin[1] + (j + 0.5) * h;
      const long a = std::lround((x + w) / (2 * w) * n), b = std::lround((y + w) / (2 * w) * n);
      const double zs = s.shell->state().z()[static_cast<std::size_t>(a + (n + 1) * b)];
      for (int k = 0; k < g.cells[2]; ++k) {
        const double zc = g.origin[2] + (k + 0.5) * h;
        if (zc < zs - 0.5 * p.plate_thickness_m - 2 * h) behind += m[g.index(i, j, k)];
      }
    }
  return behind;
}

// A 1 mm plate (70 GPa, 7800 kg/m^3) deflects 11 mm under the gelatin, springs back 10 mm past its
// plane and swings on while the pancake spreads over it as a film thinner than a cell. Before the
// wet side was kept and open contacts held, the film passed through on the upswing: 19.5 % of the
// mass ended more than two cells behind the plate (now 0.47 %).
TEST(Coupling, ThinFilmOnAReboundingPlateStaysOnItsSide) {
  RigParams p;
  p.cell_m = 0.01;
  p.half_width_m = 0.08;
  p.below_m = 0.04;
  p.above_m = 0.03;
  p.plate_elements = 16;
  p.plate_thickness_m = 0.001;
  p.plate_density = 7800, p.plate_E = 7.0e10; // heavy and soft: a large, slow swing
  p.radius_m = 0.03, p.length_m = 0.06, p.standoff_m = 0.002;
  p.velocity_m_s = 140;
  Rig s = make_rig(p);
  const std::size_t centre =
      static_cast<std::size_t>(p.plate_elements / 2) * (p.plate_elements + 2);
  double leak_max = 0, zmin = 0, zmax_after = -1;
  while (s.stepper->time() < 2.0e-3) {
    s.stepper->step();
    const double zc = s.shell->state().z()[centre];
    zmin = std::min(zmin, zc);
    if (zmin < -0.005) zmax_after = std::max(zmax_after, zc);
    leak_max = std::max(leak_max, mass_behind_plate(s, p));
  }
  // The set-up does what it is meant to: the plate deflects and swings back past its plane.
  EXPECT_LT(zmin, -0.008);
  EXPECT_GT(zmax_after, 0.008);
  EXPECT_LT(leak_max, 0.01 * s.projectile_mass);
  RecordProperty("leak_max_fraction", std::to_string(leak_max / s.projectile_mass));
}

} // namespace
} // namespace si::coupling::test
