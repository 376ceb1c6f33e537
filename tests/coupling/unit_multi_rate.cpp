// Multi-rate stepping (CouplingOptions::max_ratio > 1, docs/coupling.md "Multi-rate cycle"): the
// shells sub-cycle inside the Euler's own stable step. The coupled system's momentum, the
// exchange equal and opposite, the shell's side exact (the impulses handed over sub-step by
// sub-step), the energy balance with the coupling work, and multi-rate against single rate on a
// heavy clamped plate (impulse, peak force, leakage).
#include "support_coupling.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace si::coupling::test {
namespace {

double norm(const std::array<double, 3>& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

/// A gelatin sphere on a free thin steel plate of 7.5 mm elements (10 mm cells): the shell step
/// is about a third of the Euler's, so a cycle takes several shell sub-steps.
RigParams free_steel_plate(int max_ratio) {
  RigParams p;
  p.half_width_m = 0.06;
  p.below_m = 0.03;
  p.above_m = 0.07;
  p.plate_elements = 16;
  p.plate_thickness_m = 0.003;
  p.fixed_edges = false;
  p.sphere = true;
  p.radius_m = 0.02;
  p.standoff_m = 0.003;
  p.coupling.max_ratio = max_ratio;
  return p;
}

double shell_pz(const Rig& s) {
  double pz = 0;
  for (std::size_t n = 0; n < s.shell->num_nodes(); ++n)
    pz += s.shell->mass()[n] * s.shell->state().vz()[n];
  return pz;
}

/// The coupled run's energy (driver/coupled_run.cpp): Euler, shell less its external work, and
/// the energy the penalty holds or dissipated (minus the coupling's work on both sides).
double total_energy(const Rig& s) {
  const auto& e = *s.euler;
  const auto& T = e.totals();
  const auto en = s.shell->energies();
  return e.kinetic_energy() + e.internal_energy() + T.hourglass_work_J + T.boundary_energy_J +
         T.remap_ke_lost_J + T.debris_energy_J + en.total() - en.external_work +
         s.stepper->coupling().totals().energy_J();
}

TEST(MultiRate, MomentumIsConservedAndTheShellTakesExactlyItsImpulse) {
  Rig s = make_rig(free_steel_plate(16));
  const auto p0 = s.stepper->momentum();
  const double ps0 = shell_pz(s);
  const auto& T = s.stepper->coupling().totals();
  double max_err = 0, max_shell_err = 0, force_impulse = 0;
  int max_sub = 0;
  for (int c = 0; c < 90; ++c) {
    s.stepper->step();
    max_sub = std::max(max_sub, s.stepper->last_substeps());
    force_impulse += s.stepper->contact_force()[2] * s.stepper->last_dt();
    const auto p = s.stepper->momentum();
    const std::array<double, 3> d{p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
    max_err = std::max(max_err, norm(d) / norm(p0));
    // What the shell took = what was handed to it, less the last hand-over (still in fext).
    const double taken = T.impulse_on_shell_N_s[2] - s.stepper->coupling().in_fext_impulse()[2];
    max_shell_err = std::max(max_shell_err, std::abs(shell_pz(s) - ps0 - taken) / norm(p0));
  }
  std::printf("multi-rate free plate: up to %d shell steps a cycle, t = %.3g s, momentum error "
              "%.2e, shell side %.2e\n",
              max_sub, s.stepper->time(), max_err, max_shell_err);
  EXPECT_GE(max_sub, 3) << "the shells must sub-cycle";
  // Not vacuous: the plate took a real share of the momentum.
  EXPECT_LT(shell_pz(s), -0.05 * norm(p0));
  // The exchange equal and opposite (the last hand-over included on the shell's side) ...
  std::array<double, 3> sum{};
  for (int k = 0; k < 3; ++k) sum[k] = T.impulse_on_fluid_N_s[k] + T.impulse_on_shell_N_s[k];
  EXPECT_LT(norm(sum) / norm(T.impulse_on_fluid_N_s), 1e-13);
  // ... the cycle's contact force is the mean of its sub-steps' (its impulse is theirs) ...
  EXPECT_NEAR(force_impulse, T.impulse_on_shell_N_s[2], 1e-12 * std::abs(force_impulse));
  // ... the shell received every sub-step's impulse exactly (a hand-over divided by a step the
  // shell does not take, or one sub-step's impulse lost, shows here) ...
  EXPECT_LT(max_shell_err, 1e-14);
  // ... and the whole system to the Euler solver's own round-off, as in single rate
  // (Coupling.MomentumOfTheFreeFlyingSystemIsConserved).
  EXPECT_LT(max_err, 1e-9);
}

/// Steps until a cycle sub-cycles the shells; returns the time the first contact was seen.
double until_multi_rate(Rig& s) {
  double t_contact = -1;
  for (int c = 0; c < 5000 && s.stepper->last_substeps() <= 1; ++c) {
    s.stepper->step();
    if (t_contact < 0 && s.stepper->coupling().active_points() > 0) t_contact = s.stepper->time();
  }
  return t_contact;
}

TEST(MultiRate, SingleRateUntilTheContactIsWarmThenWholeShellSteps) {
  Rig s = make_rig(free_steel_plate(16));
  const double t_contact = until_multi_rate(s);
  ASSERT_GT(s.stepper->last_substeps(), 1) << "the shells must sub-cycle";
  ASSERT_GT(t_contact, 0);
  // The first sub-cycled cycle starts kWarmupTransits = 4 cell transits into the contact.
  const double warm = 4 * s.stepper->coupling().cell_transit_s();
  const double t_start = s.stepper->time() - s.stepper->last_dt();
  EXPECT_GE(t_start - t_contact, warm * (1 - 1e-12));
  EXPECT_LT(t_start - t_contact, warm + 1.5 * s.shell->stable_dt());

  const double edt = s.euler->next_dt(), sdt = s.shell->stable_dt();
  const int n = static_cast<int>(std::floor(edt / sdt));
  ASSERT_GE(n, 3);
  EXPECT_DOUBLE_EQ(s.stepper->next_dt(), n * sdt);
  EXPECT_LE(s.stepper->next_dt(), edt);
  const long long shell_cycles = s.shell->state().cycle;
  s.stepper->step();
  EXPECT_EQ(s.stepper->last_substeps(), n);
  EXPECT_NEAR(s.stepper->last_dt(), n * sdt, 1e-6 * sdt);
  EXPECT_EQ(s.shell->state().cycle - shell_cycles, n);
  EXPECT_EQ(s.euler->time(), s.shell->time());
  EXPECT_EQ(s.stepper->substep_forces().size(), static_cast<std::size_t>(n));
  // A limit below the shell's step (a refused cycle taken again) gives one shell step.
  const double sdt1 = s.shell->stable_dt();
  s.stepper->step(0.5 * sdt1);
  EXPECT_EQ(s.stepper->last_substeps(), 1);
  EXPECT_DOUBLE_EQ(s.stepper->last_dt(), 0.5 * sdt1);
  // The cap: at most multi_rate_max_ratio shell steps per Euler step.
  Rig capped = make_rig(free_steel_plate(2));
  until_multi_rate(capped);
  EXPECT_EQ(capped.stepper->last_substeps(), 2);
}

TEST(MultiRate, EnergyBalanceHoldsWithTheCouplingWork) {
  for (const int ratio : {1, 16}) {
    Rig s = make_rig(free_steel_plate(ratio));
    const double e0 = total_energy(s);
    // The error over the whole run, and its change over the sub-cycled cycles alone.
    double max_err = 0, drift = 0, wf_multi = 0;
    int multi = 0;
    while (s.stepper->time() < 2.2e-4) {
      const double before = total_energy(s), wf0 = s.stepper->coupling().totals().work_on_fluid_J;
      s.stepper->step();
      const double e = total_energy(s);
      max_err = std::max(max_err, std::abs(e - e0) / e0);
      if (s.stepper->last_substeps() > 1)
        ++multi, drift += (e - before) / e0,
            wf_multi += s.stepper->coupling().totals().work_on_fluid_J - wf0;
    }
    const double wf = s.stepper->coupling().totals().work_on_fluid_J;
    std::printf("ratio %d: t = %.3g s, energy error %.2e; %d sub-cycled cycles, their energy "
                "change %.2e of E0, coupling work on the fluid in them %.3g J (all %.3g J, E0 "
                "%.3g J)\n",
                ratio, s.stepper->time(), max_err, multi, drift, wf_multi, wf, e0);
    EXPECT_LT(wf, -0.02 * e0) << "the coupling must have worked";
    EXPECT_LT(max_err, 2e-3) << "ratio " << ratio;
    if (ratio > 1) {
      ASSERT_GT(multi, 30);
      EXPECT_LT(wf_multi, -0.01 * e0) << "the coupling must work in the sub-cycled cycles";
      EXPECT_LT(std::abs(drift), 5e-4); // measured 6.5e-5
    }
  }
}

/// Impulse, peak force (over the shell steps) and leakage of the 100 m/s cylinder on the heavy
/// clamped steel plate (CoupledImpact.HeavyFixedPlateStopsTheGelatinWithImpulseNearMV0) to 1.5 ms.
struct Outcome {
  double impulse = 0, peak = 0, leak = 0, t = 0;
  long long cycles = 0;
};
Outcome heavy_plate(int max_ratio) {
  RigParams p; // 10 mm elements: the shell step is about a third of the Euler's
  p.coupling.max_ratio = max_ratio;
  Rig s = make_rig(p);
  Outcome o;
  while (s.stepper->time() < 1.5e-3) {
    s.stepper->step();
    const double fz = -s.stepper->contact_force()[2];
    o.impulse += fz * s.stepper->last_dt();
    for (const auto& f : s.stepper->substep_forces()) o.peak = std::max(o.peak, -f[2]);
  }
  o.leak = mass_below(*s.euler, p.cell_m) / s.projectile_mass;
  o.t = s.stepper->time();
  o.cycles = s.stepper->cycle();
  return o;
}

TEST(MultiRate, AgreesWithSingleRateOnAHeavyClampedPlate) {
  const Outcome one = heavy_plate(1), multi = heavy_plate(16);
  std::printf("single rate: %lld cycles, impulse %.5g N s, peak %.5g N, leak %.2e\n", one.cycles,
              one.impulse, one.peak, one.leak);
  std::printf("multi-rate:  %lld cycles, impulse %.5g N s, peak %.5g N, leak %.2e\n", multi.cycles,
              multi.impulse, multi.peak, multi.leak);
  EXPECT_LT(multi.cycles, 0.6 * one.cycles) << "the Euler must take fewer, longer steps";
  EXPECT_NEAR(multi.impulse / one.impulse, 1.0, 0.01);
  EXPECT_NEAR(multi.peak / one.peak, 1.0, 0.05);
  EXPECT_LT(multi.leak, 0.02);
}

} // namespace
} // namespace si::coupling::test
