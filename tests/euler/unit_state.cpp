// save_state / restore_state: a restored solver redoes its steps bitwise (fields, totals, clock,
// sweep order), also after a step that threw half-way or broke down on a planted NaN, and a
// retry with half the step takes that step.
#include "core/error.hpp"
#include "euler/euler_solver.hpp"
#include "support_euler.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

using namespace si::euler;
using si::euler::test::random_sphere_box;

namespace {

// Everything a step changes, as doubles: the state block, then the scalars and the totals.
std::vector<double> record(const EulerSolver& s) {
  const auto block = s.state().block();
  std::vector<double> r(block.begin(), block.end());
  const Totals& T = s.totals();
  for (double v :
       {s.time(), s.last_dt(), s.next_dt(), s.initial_dt(), T.viscous_work_J, T.hourglass_work_J,
        T.remap_ke_J, T.remap_ke_lost_J, T.boundary_energy_J, T.debris_energy_J})
    r.push_back(v);
  r.push_back(static_cast<double>(s.cycle()));
  for (const auto* a : {&T.wall_impulse_N_s, &T.outflow_momentum_N_s, &T.discarded_momentum_N_s,
                        &T.initial_momentum_N_s})
    r.insert(r.end(), a->begin(), a->end());
  r.insert(r.end(), T.face_impulse_z_N_s.begin(), T.face_impulse_z_N_s.end());
  r.insert(r.end(), T.outflow_mass_kg.begin(), T.outflow_mass_kg.end());
  r.insert(r.end(), T.debris_mass_kg.begin(), T.debris_mass_kg.end());
  for (unsigned char a : s.active().mask()) r.push_back(a);
  return r;
}

// Bitwise equality (memcmp: NaN-safe, tells -0 from +0).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void steps(EulerSolver& s, int n) {
  for (int i = 0; i < n; ++i) s.step();
}

// Index of a node with mass near the middle of the sphere.
std::size_t massive_node(const EulerSolver& s) {
  const auto& g = s.grid();
  const std::size_t nd = s.node_index(g.cells[0] / 2 - 1, g.cells[1] / 2 - 1, g.cells[2] / 2);
  EXPECT_GT(s.node_mass()[nd], 0.0);
  return nd;
}

// A solver run `before` steps and saved; then `after` steps recorded (`first`) and restored to
// the save again.
struct Saved {
  EulerSolver s;
  EulerSnapshot snap;
  std::vector<double> at_save, first;
};

Saved save_and_run(unsigned seed, int before, int after) {
  Saved r{random_sphere_box(seed), {}, {}, {}};
  steps(r.s, before);
  r.s.save_state(r.snap);
  r.at_save = record(r.s);
  steps(r.s, after);
  r.first = record(r.s);
  r.s.restore_state(r.snap);
  return r;
}

} // namespace

TEST(State, RestoreRedoesStepsBitwise) {
  // Odd: the sweep order after the save is the reversed one.
  Saved r = save_and_run(3, 5, 7);
  ASSERT_FALSE(same_bits(r.first, r.at_save));
  EXPECT_TRUE(same_bits(record(r.s), r.at_save));
  steps(r.s, 7);
  EXPECT_TRUE(same_bits(record(r.s), r.first));
  // And once more from the same snapshot (restore does not consume it).
  r.s.restore_state(r.snap);
  steps(r.s, 7);
  EXPECT_TRUE(same_bits(record(r.s), r.first));
}

TEST(State, RestoreAfterExceptionMidStep) {
  Saved r = save_and_run(5, 4, 3);
  // Steps that die after a phase: cells, nodes and totals are half-way updated.
  for (auto phase :
       {EulerSolver::Phase::lagrange, EulerSolver::Phase::remap, EulerSolver::Phase::refresh}) {
    EXPECT_THROW(r.s.step(std::numeric_limits<double>::infinity(),
                          [phase](EulerSolver::Phase p) {
                            if (p == phase) throw si::SolverError("planted failure");
                          }),
                 si::SolverError);
    r.s.restore_state(r.snap);
  }
  steps(r.s, 3);
  EXPECT_TRUE(same_bits(record(r.s), r.first));
}

TEST(State, RestoreAfterBreakdownOnPlantedNaN) {
  Saved r = save_and_run(9, 2, 4);
  r.s.set_node_velocity(massive_node(r.s), std::nan(""), 0.0, 0.0);
  EXPECT_THROW(r.s.step(), si::SolverError);
  r.s.restore_state(r.snap);
  steps(r.s, 4);
  EXPECT_TRUE(same_bits(record(r.s), r.first));
}

TEST(State, RetryWithHalfTheStep) {
  EulerSolver s = random_sphere_box(13);
  steps(s, 3);
  EulerSnapshot snap;
  s.save_state(snap);
  const double t0 = s.time();
  const long long c0 = s.cycle();
  s.step();
  const double dt = s.last_dt();
  ASSERT_GT(dt, 0.0);
  s.restore_state(snap);
  s.step(0.5 * dt);
  EXPECT_EQ(s.last_dt(), 0.5 * dt);
  EXPECT_EQ(s.time(), t0 + 0.5 * dt);
  EXPECT_EQ(s.cycle(), c0 + 1);
  // The same half step from the snapshot again: the same state.
  const std::vector<double> half = record(s);
  s.restore_state(snap);
  s.step(0.5 * dt);
  EXPECT_TRUE(same_bits(record(s), half));
  EXPECT_NO_THROW(steps(s, 5));
}

TEST(State, RestoreRejectsAnotherGrid) {
  EulerSolver a = random_sphere_box(1);
  EulerSnapshot snap;
  a.save_state(snap);
  snap.fields.pop_back();
  EXPECT_THROW(a.restore_state(snap), std::invalid_argument);
}

TEST(State, CopiedSolverOwnsItsState) {
  // EulerState's views point into its own block: a copy must not write into the original.
  EulerSolver a = random_sphere_box(2);
  const std::vector<double> before = record(a);
  EulerSolver b = a;
  steps(b, 2);
  EXPECT_TRUE(same_bits(record(a), before));
  steps(a, 2);
  EXPECT_TRUE(same_bits(record(a), record(b)));
}
