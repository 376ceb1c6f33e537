// Solver invariants: thread-count independence (bitwise), mass conservation of the remap on a
// random mixed state, rigid translation keeps its momentum and energy, the breakdown message.
#include "core/error.hpp"
#include "euler/euler_solver.hpp"
#include "support_euler.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <omp.h>
#include <random>

using namespace si::euler;
using si::euler::test::random_sphere_box;

namespace {
MaterialModel gel() {
  return hugoniot_material("gelatin", 950, 1483, 2.0);
}

} // namespace

TEST(Solver, BitwiseIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  std::vector<double> r[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    SolverOptions opt;
    opt.parallel_min_cells = 1; // this small box must still run on both threads
    EulerSolver s = random_sphere_box(7, opt);
    for (int it = 0; it < 30; ++it) s.step();
    r[t].assign(s.mass(0).begin(), s.mass(0).end());
    r[t].insert(r[t].end(), s.energy(0).begin(), s.energy(0).end());
    r[t].insert(r[t].end(), s.velocity(2).begin(), s.velocity(2).end());
    r[t].push_back(s.time());
    // The reductions too (per-plane partial sums, summed in plane order).
    const Totals& T = s.totals();
    for (double v : {T.viscous_work_J, T.hourglass_work_J, T.remap_ke_J, T.remap_ke_lost_J,
                     T.boundary_energy_J, T.wall_impulse_N_s[2], T.outflow_momentum_N_s[2],
                     s.kinetic_energy(), s.internal_energy()})
      r[t].push_back(v);
    for (unsigned char a : s.active().mask()) r[t].push_back(a);
  }
  omp_set_num_threads(saved);
  ASSERT_EQ(r[0].size(), r[1].size());
  std::size_t diff = 0;
  for (std::size_t i = 0; i < r[0].size(); ++i) diff += r[0][i] != r[1][i];
  EXPECT_EQ(diff, 0u);
}

/// One real cycle (Lagrange step, remap unless `skip_remap`, refresh) of the random box: the mass
/// and momentum balances (what left through outflow faces or went into walls counted) and how
/// far the centre of mass moved against p_z / M dt.
struct CycleCheck {
  double mass_err = 0, momentum_err = 0, com_shift = 0, com_expected = 0;
};

CycleCheck one_cycle(bool skip_remap) {
  EulerSolver s = random_sphere_box(11);
  const si::GridSpec& g = s.grid();
  auto com_z = [&] {
    double m = 0, mz = 0;
    for (int k = 0; k < g.cells[2]; ++k)
      for (int j = 0; j < g.cells[1]; ++j)
        for (int i = 0; i < g.cells[0]; ++i) {
          const double mc = s.mass(0)[g.index(i, j, k)];
          m += mc, mz += mc * (g.origin[2] + (k + 0.5) * g.spacing[2]);
        }
    return mz / m;
  };
  const double m0 = s.total_mass(0);
  const auto p0 = s.momentum();
  const double z0 = com_z();
  const double dt = s.next_dt();
  s.lagrange_step(dt);
  if (!skip_remap) s.remap(dt);
  s.refresh();
  CycleCheck c;
  const auto& T = s.totals();
  c.mass_err = std::abs(s.total_mass(0) + T.outflow_mass_kg[0] - m0) / m0;
  const auto p1 = s.momentum();
  for (int d = 0; d < 3; ++d)
    c.momentum_err = std::max(c.momentum_err, std::abs(p1[d] + T.outflow_momentum_N_s[d] +
                                                       T.wall_impulse_N_s[d] - p0[d]) /
                                                  std::abs(m0 * 80));
  c.com_shift = com_z() - z0;
  c.com_expected = p0[2] / m0 * dt;
  return c;
}

// A real step (the Lagrange step moves the faces, the remap carries mass and momentum through
// the fixed grid): mass and momentum balance to round-off, and the centre of mass moves as
// p_z / M dt says (within 10 %: face and node velocities differ). The same checks on a cycle
// whose remap is skipped (a broken remap) must fail: the centre of mass does not move.
TEST(Solver, RemapConservesMassAndMomentumOnRandomState) {
  const CycleCheck c = one_cycle(false);
  EXPECT_LT(c.mass_err, 1e-13);
  EXPECT_LT(c.momentum_err, 1e-12);
  ASSERT_LT(c.com_expected, -1e-6); // the box moves down by more than a micrometre a step
  EXPECT_NEAR(c.com_shift / c.com_expected, 1.0, 0.1);
  RecordProperty("com_ratio", std::to_string(c.com_shift / c.com_expected));
  RecordProperty("momentum_err", std::to_string(c.momentum_err));
  const CycleCheck broken = one_cycle(true);
  EXPECT_EQ(broken.com_shift, 0.0);
  EXPECT_GT(std::abs(broken.com_shift / broken.com_expected - 1.0), 0.1);
}

TEST(Solver, NegativeDensityNamesCellMaterialTimeCause) {
  si::GridSpec g;
  g.cells = {4, 4, 4};
  g.spacing = {0.01, 0.01, 0.01};
  std::array<FaceBc, 6> bc;
  bc.fill(FaceBc::wall);
  EulerSolver s(g, {gel(), void_material()}, bc);
  for (std::size_t c = 0; c < g.num_cells(); ++c) s.set_material(c, 0, 0.5, 950, 0);
  s.fill_void();
  s.set_material(g.index(1, 2, 3), 0, -0.1, 950, 0); // corrupt one cell
  try {
    s.initialise();
    s.step();
    FAIL() << "no error";
  } catch (const si::SolverError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("(1,2,3)"), std::string::npos) << w;
    EXPECT_NE(w.find("gelatin"), std::string::npos) << w;
    EXPECT_NE(w.find("t = "), std::string::npos) << w;
    EXPECT_NE(w.find("density"), std::string::npos) << w;
  }
}
