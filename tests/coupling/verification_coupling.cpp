// Coupled impacts on coarse grids: a gelatin cylinder stopped by a heavy fixed stiff plate
// (leakage, impulse ~ m V0), and a light free plate taking the momentum the gelatin loses.
#include "support_coupling.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace si::coupling::test {
namespace {

TEST(CoupledImpact, HeavyFixedPlateStopsTheGelatinWithImpulseNearMV0) {
  RigParams p; // 10 mm cells, 0.2 m steel plate 10 mm thick, clamped edges; cylinder 50x50 mm
  p.plate_elements = 10;
  Rig s = make_rig(p);
  const double mv0 = s.projectile_mass * p.velocity_m_s;
  double impulse = 0, peak = 0;
  const double t_end = 1.5e-3; // 3 l / V0: the cylinder has flattened and spread
  while (s.stepper->time() < t_end) {
    s.stepper->step();
    const double fz = -s.stepper->contact_force()[2]; // on the plate, downwards positive
    impulse += fz * s.stepper->last_dt();
    peak = std::max(peak, fz);
  }
  const double leak = mass_below(*s.euler, p.cell_m) / s.projectile_mass;
  const double ratio = impulse / mv0;
  const double left = -(s.euler->momentum()[2] + s.euler->totals().outflow_momentum_N_s[2]) / mv0;
  std::printf("fixed plate: impulse/(m V0) = %.4f, gelatin z-momentum left/(m V0) = %.4f, peak "
              "force %.4g N, leakage %.3e, max penetration %.3g mm, support impulse z %.4g N s\n",
              ratio, left, peak, leak, 1e3 * s.stepper->coupling().max_penetration(),
              s.stepper->support_impulse()[2]);
  RecordProperty("impulse_ratio", std::to_string(ratio));
  RecordProperty("leakage", std::to_string(leak));
  EXPECT_LT(leak, 0.02);
  // A fluid jet spreading on a wall does not rebound (restitution ~0): the impulse tends to m V0
  // as the axial momentum turns radial. Measured: 0.901 at 3 l/V0, 0.910 at 4 l/V0 (the rest is
  // still axial momentum of the gelatin, `left`): the sum is m V0 by conservation.
  EXPECT_GT(ratio, 0.85);
  EXPECT_LT(ratio, 1.05);
  EXPECT_NEAR(ratio + left, 1.0, 1e-6);
  EXPECT_GT(left, -0.05); // no rebound to speak of
  // Water-hammer estimate of the peak: rho Us V0 A with Us = c0 + s V0.
  const double area = M_PI * p.radius_m * p.radius_m;
  const double hammer = p.rho0 * (p.c0 + p.s_hugoniot * p.velocity_m_s) * p.velocity_m_s * area;
  std::printf("peak / water hammer = %.3f\n", peak / hammer);
  EXPECT_GT(peak, 0.2 * hammer);
  EXPECT_LT(peak, 1.5 * hammer);
  // Plate momentum = impulse taken from the gelatin + support impulse (exact bookkeeping).
  double ps = 0;
  for (std::size_t n = 0; n < s.shell->num_nodes(); ++n)
    ps += s.shell->mass()[n] * s.shell->state().vz()[n];
  const auto& T = s.stepper->coupling().totals();
  const double taken = T.impulse_on_shell_N_s[2] - s.stepper->coupling().in_fext_impulse()[2];
  EXPECT_NEAR(ps, taken + s.stepper->support_impulse()[2], 1e-10 * mv0);
}

TEST(CoupledImpact, LightFreePlateTakesTheMomentumTheGelatinLoses) {
  RigParams p;
  p.fixed_edges = false;
  p.plate_thickness_m = 0.002;
  p.plate_density = 2700, p.plate_E = 7e10; // 2 mm aluminium, free: 0.22 kg vs 0.1 kg gelatin
  Rig s = make_rig(p);
  const double pe0 = s.euler->momentum()[2];
  const double t_end = 0.5e-3;
  while (s.stepper->time() < t_end) s.stepper->step();
  double ps = 0;
  for (std::size_t n = 0; n < s.shell->num_nodes(); ++n)
    ps += s.shell->mass()[n] * s.shell->state().vz()[n];
  const auto& T = s.euler->totals();
  const double lost = (s.euler->momentum()[2] + T.outflow_momentum_N_s[2]) - pe0; // > 0
  const double in_transit = s.stepper->coupling().in_fext_impulse()[2];
  std::printf("free plate: plate momentum %.6g N s, gelatin loss %.6g N s, in transit %.3g, "
              "relative mismatch %.3e\n",
              ps, lost, in_transit, std::abs(-ps - in_transit - lost) / lost);
  EXPECT_GT(lost, 0.1 * std::abs(pe0)); // a real exchange
  EXPECT_LT(std::abs(-ps - in_transit - lost) / lost, 1e-8);
  // The plate moves down, slower than the gelatin started.
  double mplate = 0;
  for (double m : s.shell->mass()) mplate += m;
  EXPECT_LT(ps / mplate, 0.0);
  EXPECT_GT(ps / mplate, -p.velocity_m_s);
}

} // namespace
} // namespace si::coupling::test
