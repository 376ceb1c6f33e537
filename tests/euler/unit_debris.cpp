// Near-empty ("debris") cells: a spray of gelatin traces in void, pulled apart by a diverging
// velocity field, so that cells drain through both faces of one sweep. Round-off must never
// leave a material with mass but no volume (or the reverse), and what the solver removes as
// debris is accounted for in the mass, momentum and energy balances.
#include "euler/euler_solver.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

using namespace si::euler;

namespace {
MaterialModel gel() {
  MaterialModel m = hugoniot_material("gelatin", 950, 1483, 2.0);
  m.pressure_cutoff_Pa = -1e5; // a little tension, as in the calibrated gelatin
  return m;
}

// Spray: every third cell holds a trace (volume fraction 1e-8 .. 1e-3), the centre a blob;
// node velocities point away from the centre (0-300 m/s) with a random part (seed 3: towards
// it in x, so that material also flows in through outflow faces).
EulerSolver spray(unsigned seed) {
  si::GridSpec g;
  g.cells = {18, 18, 18};
  g.spacing = {0.004, 0.004, 0.004};
  std::array<FaceBc, 6> bc;
  bc.fill(FaceBc::outflow);
  EulerSolver s(g, {gel(), void_material()}, bc);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  const auto blob = sphere_fractions(g, {0.036, 0.036, 0.036}, 0.012, 3);
  for (std::size_t c = 0; c < g.num_cells(); ++c) {
    double f = blob[c];
    if (f == 0 && u01(rng) < 0.33) f = std::pow(10.0, -8 + 5 * u01(rng));
    if (f > 0) s.set_material(c, 0, f, 950 * (1 + 0.05 * u01(rng)), 2e3 * u01(rng));
  }
  s.fill_void();
  s.initialise();
  for (int k = 0; k <= 18; ++k)
    for (int j = 0; j <= 18; ++j)
      for (int i = 0; i <= 18; ++i) {
        const std::size_t n = s.node_index(i, j, k);
        if (!(s.node_mass()[n] > 0)) continue;
        const double r[3] = {i - 9.0, j - 9.0, k - 9.0};
        double u[3];
        for (int d = 0; d < 3; ++d) u[d] = 300 * r[d] / 9.0 + 60 * (u01(rng) - 0.5);
        if (seed == 3) u[0] = -u[0]; // converging in x: void flows in through the x faces
        s.set_node_velocity(n, u[0], u[1], u[2]);
      }
  s.initialise();
  return s;
}
} // namespace

TEST(Debris, DrainingTracesKeepMassAndVolumeConsistent) {
  for (unsigned seed : {1u, 2u, 3u}) {
    EulerSolver s = spray(seed);
    const double m0 = s.total_mass(0);
    std::size_t bad = 0, traces = 0;
    for (int it = 0; it < 60; ++it) {
      ASSERT_NO_THROW(s.step()) << "seed " << seed << ", cycle " << it;
      const auto mass = s.mass(0), vol = s.volume(0);
      for (std::size_t c = 0; c < mass.size(); ++c) {
        // A material has mass exactly where it has volume, and a density within reason.
        const bool has_m = mass[c] > 0, has_v = vol[c] > 0;
        if (mass[c] < 0 || vol[c] < 0 || has_m != has_v) {
          ++bad;
          continue;
        }
        if (has_m) {
          const double rho = mass[c] / vol[c];
          if (!(rho > 1.0 && rho < 10 * 950)) ++bad;
          if (vol[c] < 1e-6 * s.cell_volume()) ++traces;
        }
      }
    }
    std::printf("seed %u: %zu trace cell-cycles (vf < 1e-6), debris removed %.2e of the mass, "
                "%zu inconsistent cell-cycles\n",
                seed, traces, s.totals().debris_mass_kg[0] / m0, bad);
    EXPECT_EQ(bad, 0u) << "seed " << seed;
    EXPECT_GT(traces, 0u) << "the spray must hold traces for the test to mean anything";
    // Mass: what is in the grid + what left + what was removed as debris.
    const auto& T = s.totals();
    const double m1 = s.total_mass(0) + T.outflow_mass_kg[0] + T.debris_mass_kg[0];
    EXPECT_NEAR(m1, m0, 1e-13 * m0) << "seed " << seed;
    EXPECT_LE(T.debris_mass_kg[0], 1e-9 * m0) << "debris removal must stay round-off sized";
  }
}
