// A coupled step redone: k cycles into the impact, save (stepper: shell + coupling + its own;
// the Euler solver by copy), n cycles recorded, restore, the same n cycles again: bitwise equal.
#include "support_coupling.hpp"

#include <cstddef>
#include <cstring>
#include <gtest/gtest.h>
#include <span>
#include <stdexcept>

namespace si::coupling::test {
namespace {

/// The bytes of a contiguous range (vector, span, array): equal bytes, equal bits.
template <class R>
std::vector<std::byte> bytes(const R& r) {
  const auto b = std::as_bytes(std::span(r));
  return {b.begin(), b.end()};
}
template <class A, class B>
bool same_bits(const A& a, const B& b) {
  return bytes(a) == bytes(b);
}

/// What n cycles leave: the shell and coupling states, the stepper's and Euler's outputs.
struct Record {
  CoupledSnapshot end;
  std::array<double, 3> momentum{}, contact_force{};
  std::vector<double> euler_u[3];
  std::vector<double> max_penetration;
};
Record run(Rig& s, int n) {
  Record r;
  for (int i = 0; i < n; ++i) {
    s.stepper->step();
    r.max_penetration.push_back(s.stepper->coupling().max_penetration());
  }
  s.stepper->save_state(r.end);
  r.momentum = s.stepper->momentum();
  r.contact_force = s.stepper->contact_force();
  for (int d = 0; d < 3; ++d) {
    const auto u = s.euler->velocity(d);
    r.euler_u[d].assign(u.begin(), u.end());
  }
  return r;
}

TEST(CouplingState, RestoreRedoesCoupledCyclesBitwise) {
  Rig s = make_rig(RigParams{});
  for (int i = 0; i < 400 && s.stepper->coupling().active_points() == 0; ++i) s.stepper->step();
  ASSERT_GT(s.stepper->coupling().active_points(), 0u) << "the gelatin must be in contact";
  for (int i = 0; i < 10; ++i) s.stepper->step();

  CoupledSnapshot snap;
  s.stepper->save_state(snap);
  const euler::EulerSolver euler_saved = *s.euler;
  const Record first = run(s, 30);
  *s.euler = euler_saved;
  s.stepper->restore_state(snap);
  const Record again = run(s, 30);

  const shell::ShellState &a = first.end.shell.state, &b = again.end.shell.state;
  EXPECT_TRUE(same_bits(a.x(), b.x()) && same_bits(a.vz(), b.vz()) &&
              same_bits(a.external_forces(), b.external_forces()) &&
              same_bits(a.internal_forces(), b.internal_forces()) &&
              same_bits(a.point_strains(), b.point_strains()));
  EXPECT_EQ(a.cycle, b.cycle);
  const CouplingState &ca = first.end.coupling.state, &cb = again.end.coupling.state;
  EXPECT_TRUE(same_bits(ca.pd, cb.pd));
  EXPECT_TRUE(same_bits(ca.pside, cb.pside));
  EXPECT_TRUE(same_bits(ca.js, cb.js));
  EXPECT_TRUE(same_bits(ca.fext_added, cb.fext_added));
  EXPECT_TRUE(same_bits(ca.totals.impulse_on_shell_N_s, cb.totals.impulse_on_shell_N_s));
  EXPECT_EQ(std::memcmp(&ca.totals.work_on_shell_J, &cb.totals.work_on_shell_J, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&ca.totals.work_on_fluid_J, &cb.totals.work_on_fluid_J, sizeof(double)), 0);
  EXPECT_TRUE(same_bits(first.momentum, again.momentum));
  EXPECT_TRUE(same_bits(first.contact_force, again.contact_force));
  EXPECT_TRUE(same_bits(first.max_penetration, again.max_penetration));
  for (int d = 0; d < 3; ++d) EXPECT_TRUE(same_bits(first.euler_u[d], again.euler_u[d]));
  EXPECT_EQ(first.end.cycle, again.end.cycle);
}

TEST(CouplingState, RestoreRejectsASnapshotOfAnotherModel) {
  Rig a = make_rig(RigParams{});
  RigParams q;
  q.plate_elements = 10;
  Rig b = make_rig(q);
  CouplingSnapshot snap;
  a.stepper->coupling().save_state(snap);
  CoupledSnapshot whole;
  a.stepper->save_state(whole);
  EXPECT_THROW(b.stepper->restore_state(whole), std::invalid_argument);
}

} // namespace
} // namespace si::coupling::test
