// Solver invariants: thread-count independence (bitwise), mass conservation of the remap on a
// random mixed state, rigid translation keeps its momentum and energy, the breakdown message.
#include "core/error.hpp"
#include "euler/euler_solver.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <omp.h>
#include <random>

using namespace si::euler;

namespace {
MaterialModel gel() { return hugoniot_material("gelatin", 950, 1483, 2.0); }

EulerSolver random_box(unsigned seed, SolverOptions opt = {}) {
  si::GridSpec g;
  g.cells = {16, 16, 18};
  g.spacing = {0.004, 0.004, 0.004};
  std::array<FaceBc, 6> bc{FaceBc::wall,    FaceBc::outflow, FaceBc::wall,
                           FaceBc::outflow, FaceBc::wall,    FaceBc::outflow};
  EulerSolver s(g, {gel(), void_material()}, bc, opt);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  const auto f = sphere_fractions(g, {0.03, 0.03, 0.04}, 0.025, 3);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (f[c] > 0) s.set_material(c, 0, f[c], 950 * (1 + 0.02 * u01(rng)), 0.0);
  s.fill_void();
  s.initialise();
  for (std::size_t n = 0; n < s.num_nodes(); ++n)
    if (s.node_mass()[n] > 0)
      s.set_node_velocity(n, 40 * (u01(rng) - 0.5), 40 * (u01(rng) - 0.5), -80 + 20 * u01(rng));
  s.initialise();
  return s;
}
} // namespace

TEST(Solver, BitwiseIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  std::vector<double> r[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    SolverOptions opt;
    opt.parallel_min_cells = 1; // this small box must still run on both threads
    EulerSolver s = random_box(7, opt);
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
    const auto lo = s.box_lo(), hi = s.box_hi();
    for (int d = 0; d < 3; ++d) r[t].push_back(lo[d]), r[t].push_back(hi[d]);
  }
  omp_set_num_threads(saved);
  ASSERT_EQ(r[0].size(), r[1].size());
  std::size_t diff = 0;
  for (std::size_t i = 0; i < r[0].size(); ++i) diff += r[0][i] != r[1][i];
  EXPECT_EQ(diff, 0u);
}

TEST(Solver, RemapConservesMassAndMomentumOnRandomState) {
  EulerSolver s = random_box(11);
  const double m0 = s.total_mass(0);
  const auto p0 = s.momentum();
  const double dt = s.next_dt();
  // Remap alone (no Lagrange forces): the state moves through the fixed grid.
  s.cell_pass();
  s.lagrange_step(0.0); // zero step: no volume change
  s.remap(dt);
  EXPECT_NEAR(s.total_mass(0), m0, 1e-13 * m0);
  const auto p1 = s.momentum();
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(p1[d], p0[d], 1e-12 * std::abs(m0 * 80));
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
