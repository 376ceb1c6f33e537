// z-momentum balance of a coarse rigid-plate run (Wilbeck 117 m/s, 10 mm cells, quarter model):
// at every instant m V0 = gelatin momentum + impulse given to the walls + momentum carried out
// through outflow faces + momentum discarded (set-up constraints, massless nodes). Asserts the
// balance per phase and in the histories, and that nothing is discarded, so the plate impulse
// is the momentum the gelatin actually lost.
#include "driver/run.hpp"
#include "io/case/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>

namespace {
si::Case coarse_case() {
  return si::io::load_case(std::string(SI_RESOURCE_DIR) + "/cases/wilbeck_117_coarse.toml");
}
} // namespace

// Each phase of the cycle changes the gelatin's momentum only by what it gives to walls and
// outflow faces.
TEST(MomentumBalance, EachPhaseClosesOnCoarsePlate) {
  const si::Case c = coarse_case();
  const auto model = si::driver::make_rigid_plate_model(c);
  si::euler::EulerSolver s(model.grid, model.materials, model.bc);
  si::Case placed = c;
  placed.projectile.standoff_m = model.standoff_m;
  const auto frac = si::driver::projectile_fractions(placed, model.grid, false);
  const double rho0 = c.projectile.density_kg_m3, v0 = c.projectile.velocity_m_s;
  for (std::size_t i = 0; i < frac.size(); ++i)
    if (frac[i] > 1e-12) s.set_material(i, 0, std::min(frac[i], 1.0), rho0, 0.0);
  s.fill_void();
  s.set_velocity_where_mass(0, 0, -v0);
  s.initialise();
  const double mv0 = -s.total_mass(0) * v0;
  // The nose starts clear of the wall's cell layer: no momentum is lost at set-up.
  EXPECT_LT(std::abs(s.momentum()[2] - mv0), 1e-12 * std::abs(mv0));
  EXPECT_LT(std::abs(s.totals().discarded_momentum_N_s[2]), 1e-12 * std::abs(mv0));
  double worst[3] = {0, 0, 0}; // largest unexplained change per phase: lagrange, remap, refresh
  const double t_end = 0.5 * c.run.end_time_s;
  long long cycles = 0;
  while (s.time() < t_end) {
    // The real cycle (EulerSolver::step, sweep order alternating), observed after each phase.
    using Phase = si::euler::EulerSolver::Phase;
    si::euler::Totals T0 = s.totals(), T1 = T0;
    double a = s.momentum()[2], b = a, cc = a;
    s.step(std::numeric_limits<double>::infinity(), [&](Phase ph) {
      const double m = s.momentum()[2];
      if (ph == Phase::lagrange) {
        T1 = s.totals(), b = m;
        worst[0] =
            std::max(worst[0], std::abs(b - a + T1.wall_impulse_N_s[2] - T0.wall_impulse_N_s[2]));
      } else if (ph == Phase::remap) {
        const auto T2 = s.totals();
        cc = m;
        worst[1] =
            std::max(worst[1], std::abs(cc - b + T2.wall_impulse_N_s[2] - T1.wall_impulse_N_s[2] +
                                        T2.outflow_momentum_N_s[2] - T1.outflow_momentum_N_s[2]));
      } else {
        worst[2] = std::max(worst[2], std::abs(m - cc));
      }
    });
    ++cycles;
  }
  EXPECT_EQ(s.cycle(), cycles); // the cycle counter advances (the sweep order alternates)
  std::printf("worst unexplained momentum change per cycle / m V0: lagrange %.1e, remap %.1e, "
              "refresh %.1e\n",
              worst[0] / std::abs(mv0), worst[1] / std::abs(mv0), worst[2] / std::abs(mv0));
  for (double w : worst) EXPECT_LT(w, 1e-10 * std::abs(mv0));
}

// The histories' balance columns close over the whole run.
TEST(MomentumBalance, HistoriesCloseOnCoarsePlate) {
  const si::Case c = coarse_case();
  si::driver::SimulateOptions opt;
  opt.use_mesh = false;
  si::RunObserver obs;
  const auto r = si::driver::simulate(c, obs, opt);
  const auto* bal = r.history.find("momentum_balance_rel");
  ASSERT_NE(bal, nullptr);
  double worst = 0;
  for (double v : bal->values) worst = std::max(worst, std::abs(v));
  const auto& S = r.summary;
  std::printf("fractions of m V0 at t_N = 1.2: walls %.4f, gelatin %.4f, outflow %.4f, discarded "
              "%.2e; worst balance error %.1e\n",
              S.momentum_walls_ratio, S.momentum_gelatin_ratio, S.momentum_outflow_ratio,
              S.momentum_discarded_ratio, worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(std::abs(S.momentum_discarded_ratio), 1e-12);
  // The plate impulse in the metrics is the wall's share of the balance.
  EXPECT_NEAR(si::driver::rigid_plate_metrics(r.history).impulse_ratio,
              S.momentum_walls_ratio *
                  (S.projectile_mass_kg /
                   (c.projectile.density_kg_m3 * M_PI * 0.25 * c.projectile.diameter_m *
                    c.projectile.diameter_m * c.projectile.length_m)),
              1e-6);
}
