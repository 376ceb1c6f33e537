// Sparse activity (bricks): only bricks near the material are active, the set follows the
// material as it moves, and the sparse solver equals the dense one bitwise on random states,
// for any thread count and after a restore.
#include "euler/euler_solver.hpp"
#include "support_euler.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <numeric>
#include <omp.h>
#include <random>
#include <stdexcept>

using namespace si::euler;
using si::euler::test::bit_diffs;

namespace {

/// A gelatin ball (radius r cells) in a gelatin_box of `cells`. Random: density +-2 %, energy and
/// nodal velocities around (vx, 0, -60). Calm (seed 0): at rest density, moving at (vx, 0, 0).
EulerSolver moving_blob(std::array<int, 3> cells, std::array<double, 3> centre, double r, double vx,
                        unsigned seed, SolverOptions opt) {
  EulerSolver s = si::euler::test::gelatin_box(cells, opt);
  const si::GridSpec& g = s.grid();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const auto u01 = [&] { return seed == 0 ? 0.5 : u(rng); };
  const double vz = seed == 0 ? 0.0 : -60.0, a = seed == 0 ? 0.0 : 1.0;
  const auto f =
      sphere_fractions(g, {centre[0] * 0.004, centre[1] * 0.004, centre[2] * 0.004}, r * 0.004, 3);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (f[c] > 0) s.set_material(c, 0, f[c], 950 * (1 + a * 0.04 * (u01() - 0.5)), a * 1e3 * u01());
  s.fill_void();
  s.initialise();
  for (std::size_t n = 0; n < s.num_nodes(); ++n)
    if (s.node_mass()[n] > 0)
      s.set_node_velocity(n, vx + a * 30 * (u01() - 0.5), a * 30 * (u01() - 0.5),
                          vz + a * 20 * (u01() - 0.5));
  s.initialise();
  return s;
}

/// Everything a step reads or advances: the state block, the scalars and the totals.
std::vector<double> record(const EulerSolver& s) {
  const auto block = s.state().block();
  std::vector<double> r(block.begin(), block.end());
  const Totals& T = s.totals();
  for (double v : {s.time(), s.next_dt(), T.viscous_work_J, T.hourglass_work_J, T.remap_ke_J,
                   T.remap_ke_lost_J, T.boundary_energy_J, T.debris_energy_J, s.kinetic_energy(),
                   s.internal_energy()})
    r.push_back(v);
  for (const auto* a : {&T.wall_impulse_N_s, &T.outflow_momentum_N_s, &T.discarded_momentum_N_s})
    r.insert(r.end(), a->begin(), a->end());
  r.insert(r.end(), T.face_impulse_z_N_s.begin(), T.face_impulse_z_N_s.end());
  r.insert(r.end(), T.outflow_mass_kg.begin(), T.outflow_mass_kg.end());
  r.insert(r.end(), T.debris_mass_kg.begin(), T.debris_mass_kg.end());
  return r;
}

/// The active set recomputed by brute force: brick B is active iff some cell with mass lies in a
/// brick within `halo` bricks of B.
std::vector<unsigned char> expected_mask(const EulerSolver& s) {
  const auto& g = s.grid();
  const BrickSet& a = s.active();
  const int e = a.edge(), h = a.halo();
  const auto nb = a.bricks();
  std::vector<unsigned char> occ(a.num_bricks(), 0), m(a.num_bricks(), 0);
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i)
        if (s.mass(0)[g.index(i, j, k)] > 0.0) occ[a.brick_index(i / e, j / e, k / e)] = 1;
  for (int bz = 0; bz < nb[2]; ++bz)
    for (int by = 0; by < nb[1]; ++by)
      for (int bx = 0; bx < nb[0]; ++bx)
        for (int z = std::max(bz - h, 0); z <= std::min(bz + h, nb[2] - 1); ++z)
          for (int y = std::max(by - h, 0); y <= std::min(by + h, nb[1] - 1); ++y)
            for (int x = std::max(bx - h, 0); x <= std::min(bx + h, nb[0] - 1); ++x)
              if (occ[a.brick_index(x, y, z)]) m[a.brick_index(bx, by, bz)] = 1;
  return m;
}

std::vector<unsigned char> mask_of(const EulerSolver& s) {
  return {s.active().mask().begin(), s.active().mask().end()};
}

/// Lowest x brick index of the active set.
int first_active_x(const EulerSolver& s) {
  const BrickSet& a = s.active();
  int lo = a.bricks()[0];
  for (std::size_t b : a.active_list()) lo = std::min(lo, static_cast<int>(b % a.bricks()[0]));
  return lo;
}

} // namespace

TEST(Bricks, OnlyBricksNearABlobAreActive) {
  SolverOptions opt;
  opt.brick_edge = 8; // halo of one brick
  EulerSolver s = moving_blob({64, 64, 64}, {28, 28, 28}, 5, 0, 3, opt);
  EXPECT_EQ(mask_of(s), expected_mask(s));
  // The ball spans cells 23..32 in each direction: bricks 2..4, with the halo 1..5 at most
  // (fewer: the ball misses the corner bricks of that 3^3 block).
  long long n = 0;
  for (unsigned char m : s.active().mask()) n += m;
  EXPECT_GT(n, 27);
  EXPECT_LT(n, 125);
  EXPECT_EQ(s.active_cells(), n * 512);
  EXPECT_LT(s.active_cells(), s.grid().num_cells() / 4);
  // A ball in a corner brick: its 2 x 2 x 2 neighbourhood.
  EulerSolver c = moving_blob({64, 64, 64}, {3, 3, 3}, 2, 0, 3, opt);
  EXPECT_EQ(c.active_cells(), 8LL * 512);
  EXPECT_EQ(mask_of(c), expected_mask(c));
}

TEST(Bricks, ActiveSetFollowsTheMaterial) {
  SolverOptions opt;
  opt.brick_edge = 4;
  // 500 m/s along x with 4 mm cells: about a third of a cell per cycle.
  EulerSolver s = moving_blob({48, 16, 20}, {8, 8, 10}, 3.5, 500, 0, opt);
  const int x0 = first_active_x(s);
  const long long n0 = s.active_cells();
  for (int it = 0; it < 120; ++it) {
    s.step();
    ASSERT_EQ(mask_of(s), expected_mask(s)) << "cycle " << s.cycle();
  }
  // The set moved with the ball (bricks behind it left) and did not grow like a box would.
  EXPECT_GE(first_active_x(s), x0 + 2);
  EXPECT_LT(s.active_cells(), 2 * n0);
}

TEST(Bricks, HaloMustSpanTwoCells) {
  si::GridSpec g;
  g.cells = {8, 8, 8};
  g.spacing = {0.01, 0.01, 0.01};
  const std::vector<MaterialModel> mats{hugoniot_material("gelatin", 950, 1483, 2.0),
                                        void_material()};
  std::array<FaceBc, 6> bc{};
  SolverOptions opt;
  opt.brick_edge = 1, opt.brick_halo = 1;
  EXPECT_THROW(EulerSolver(g, mats, bc, opt), std::invalid_argument);
  opt.brick_halo = 2;
  EXPECT_NO_THROW(EulerSolver(g, mats, bc, opt));
  opt.brick_edge = 8, opt.brick_halo = 0;
  EXPECT_THROW(EulerSolver(g, mats, bc, opt), std::invalid_argument);
  opt.sparse = false; // the dense reference needs no halo
  EXPECT_NO_THROW(EulerSolver(g, mats, bc, opt));
}

// The sparse cycle skips only exact no-ops: on a random moving state it gives the bits of the
// dense cycle over the whole grid, for bricks down to the smallest halo allowed (2 cells), on 1
// and 2 threads. A halo too small (1 cell) loses material at the edge of the set and fails here.
TEST(Bricks, SparseEqualsDenseBitwiseOnRandomStates) {
  const int saved = omp_get_max_threads();
  for (unsigned seed : {1u}) {
    omp_set_num_threads(1);
    SolverOptions dense;
    dense.sparse = false;
    EulerSolver d = moving_blob({32, 16, 20}, {9, 8, 10}, 4, 400, seed, dense);
    for (int it = 0; it < 50; ++it) d.step();
    const auto ref = record(d);
    struct Config {
      int edge, halo, threads;
    };
    for (const Config c :
         {Config{8, 1, 1}, Config{4, 1, 1}, Config{2, 1, 1}, Config{2, 1, 2}, Config{1, 2, 1}}) {
      omp_set_num_threads(c.threads);
      SolverOptions opt;
      opt.brick_edge = c.edge, opt.brick_halo = c.halo;
      opt.parallel_min_cells = 1;
      EulerSolver s = moving_blob({32, 16, 20}, {9, 8, 10}, 4, 400, seed, opt);
      for (int it = 0; it < 50; ++it) s.step();
      if (c.edge < 8) EXPECT_LT(s.active_cells(), s.grid().num_cells()); // some bricks skipped
      EXPECT_EQ(bit_diffs(record(s), ref), 0u) << "seed " << seed << ", bricks " << c.edge
                                               << ", halo " << c.halo << ", threads " << c.threads;
    }
  }
  omp_set_num_threads(saved);
}

// restore_state derives the active bricks from the masses; the work arrays left by a later
// state (material elsewhere) must not leak into the redone steps.
TEST(Bricks, RestoreAfterTheMaterialMovedOnRedoesTheStepsBitwise) {
  SolverOptions opt;
  opt.brick_edge = 2;
  EulerSolver s = moving_blob({40, 16, 20}, {8, 8, 10}, 3.5, 500, 9, opt);
  for (int it = 0; it < 10; ++it) s.step();
  EulerSnapshot snap;
  s.save_state(snap);
  const auto mask_saved = mask_of(s);
  for (int it = 0; it < 60; ++it) s.step();
  const auto first = record(s);
  ASSERT_NE(mask_of(s), mask_saved); // the set moved on
  s.restore_state(snap);
  EXPECT_EQ(mask_of(s), mask_saved);
  for (int it = 0; it < 60; ++it) s.step();
  EXPECT_EQ(bit_diffs(record(s), first), 0u);
}

// The threaded plane and pair loops: every index once, each part a contiguous range, and the
// parts near-equal in active bricks (a cone of bricks: wide planes at one end, narrow at the
// other, as a pancake and its cylinder).
TEST(Bricks, PlanesAndPairsSplitIntoContiguousPartsOfEqualWork) {
  const std::array<int, 3> cells{24, 20, 32};
  BrickSet b(cells, 2, 0);
  const auto nb = b.bricks();
  std::vector<unsigned char> occ(b.num_bricks(), 0);
  for (int bz = 0; bz < nb[2]; ++bz)
    for (int by = 0; by < nb[1]; ++by)
      for (int bx = 0; bx < nb[0]; ++bx)
        if (bx + by < nb[0] - bz * nb[0] / nb[2]) occ[b.brick_index(bx, by, bz)] = 1;
  b.set_occupied(occ);
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const int k0 = 0, k1 = cells[2];
    std::vector<int> plane_thread(static_cast<std::size_t>(k1), -1), seen(plane_thread.size(), 0);
    b.for_planes(k0, k1, true, [&](int k) {
#pragma omp atomic
      ++seen[static_cast<std::size_t>(k)];
      plane_thread[static_cast<std::size_t>(k)] = omp_get_thread_num();
    });
    std::vector<long long> work(static_cast<std::size_t>(threads), 0);
    for (int k = k0; k < k1; ++k) {
      EXPECT_EQ(seen[static_cast<std::size_t>(k)], 1) << "plane " << k << ", " << threads;
      if (k > k0) // contiguous: the thread number never goes back
        EXPECT_GE(plane_thread[static_cast<std::size_t>(k)],
                  plane_thread[static_cast<std::size_t>(k) - 1]);
      long long w = 0; // active bricks of the plane's layer
      for (int by = 0; by < nb[1]; ++by)
        for (int bx = 0; bx < nb[0]; ++bx) w += b.active(b.brick_index(bx, by, k / 2));
      work[static_cast<std::size_t>(plane_thread[static_cast<std::size_t>(k)])] += w;
    }
    const long long total = std::accumulate(work.begin(), work.end(), 0LL);
    for (long long w : work) // within one plane's work (at most 144 bricks) of an equal share
      EXPECT_NEAR(static_cast<double>(w), static_cast<double>(total) / threads, 144.0 + nb[1])
          << threads << " threads";
    std::vector<int> pair_seen(static_cast<std::size_t>(k1) * nb[1], 0);
    b.for_pairs(k0, k1, true, [&](int k, int by) {
#pragma omp atomic
      ++pair_seen[static_cast<std::size_t>(k) * nb[1] + by];
    });
    for (int s : pair_seen) EXPECT_EQ(s, 1);
  }
  omp_set_num_threads(saved);
}
