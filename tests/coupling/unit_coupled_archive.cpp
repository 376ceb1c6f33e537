// visit_fields of CoupledSnapshot (core/archive.hpp) through the test archive: a coupled impact
// on a plate that erodes, on edge springs that yield, is saved (the Euler solver by copy),
// written to bytes, read into a fresh snapshot and restored into a fresh rig of the same model;
// the next cycles of both are bitwise equal. A buffer with a field renamed is refused.
#include "../shell/support_archive.hpp"
#include "../shell/support_state.hpp"
#include "support_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <stdexcept>
#include <string>

namespace si::coupling::test {
namespace {

using archive_test::ByteWriter;
using archive_test::read_bytes;
using archive_test::write_bytes;
using shell::test::same_bits;
using shell::test::state_difference;

/// Every member of two coupling states, bit for bit; names those that differ.
std::string coupling_difference(const CouplingState& a, const CouplingState& b) {
  std::string d;
  if (!same_bits(a.pd, b.pd)) d += " pd";
  if (!same_bits(a.pside, b.pside)) d += " pside";
  if (!same_bits(a.js, b.js)) d += " js";
  if (!same_bits(a.fext_added, b.fext_added)) d += " fext_added";
  if (!same_bits(a.handed, b.handed) || !same_bits(a.last_force, b.last_force)) d += " handed/f";
  const CouplingTotals &ta = a.totals, &tb = b.totals;
  if (!same_bits(ta.impulse_on_shell_N_s, tb.impulse_on_shell_N_s) ||
      !same_bits(ta.impulse_on_fluid_N_s, tb.impulse_on_fluid_N_s) ||
      !same_bits(ta.work_on_fluid_J, tb.work_on_fluid_J) ||
      !same_bits(ta.work_on_shell_J, tb.work_on_shell_J))
    d += " totals";
  if (a.active != b.active || !same_bits(a.max_d, b.max_d) || !same_bits(a.last_dta, b.last_dta))
    d += " active/max_d/last_dta";
  return d;
}

/// A coupled snapshot, compared member by member (not through visit_fields).
std::string snapshot_difference(const CoupledSnapshot& a, const CoupledSnapshot& b) {
  std::string d = state_difference(a.shell.state, b.shell.state) +
                  coupling_difference(a.coupling.state, b.coupling.state);
  if (a.cycle != b.cycle || !same_bits(a.last_dt, b.last_dt) ||
      !same_bits(a.shell_dt_prev, b.shell_dt_prev) || !same_bits(a.force, b.force) ||
      !same_bits(a.support_impulse, b.support_impulse))
    d += " stepper";
  return d;
}

/// What a rig holds after some cycles: its snapshot, the momentum and the Euler velocities.
struct End {
  CoupledSnapshot snap;
  std::array<double, 3> momentum{};
  std::vector<double> u[3];
};
End end_of(const Rig& r) {
  End e;
  r.stepper->save_state(e.snap);
  e.momentum = r.stepper->momentum();
  for (int d = 0; d < 3; ++d)
    e.u[d].assign(r.euler->velocity(d).begin(), r.euler->velocity(d).end());
  return e;
}
std::string difference(const End& a, const End& b) {
  std::string d = snapshot_difference(a.snap, b.snap);
  if (!same_bits(a.momentum, b.momentum)) d += " momentum";
  for (int k = 0; k < 3; ++k)
    if (!same_bits(a.u[k], b.u[k])) d += " euler_u" + std::to_string(k);
  return d;
}

/// The rig with a 2 mm plate on yielding edge springs that erodes at 0.4 % strain.
RigParams eroding_on_springs() {
  RigParams p;
  p.fixed_edges = false;
  p.spring_yield_N = 50;
  p.plate_thickness_m = 0.002;
  p.erosion_strain = 0.004;
  return p;
}

double max_slip(const Rig& r) {
  double slip = 0;
  for (double v : r.shell->state().spring_slip()) slip = std::max(slip, std::abs(v));
  return slip;
}

TEST(CoupledArchive, RestartFromBytesIsBitwiseWithErosionAndSprings) {
  const RigParams p = eroding_on_springs();
  Rig a = make_rig(p);
  for (int i = 0; i < 400 && (a.shell->eroded_count() == 0 || max_slip(a) == 0); ++i)
    a.stepper->step();
  ASSERT_GT(a.shell->eroded_count(), 0u) << "the plate must erode before the save";
  ASSERT_GT(max_slip(a), 0.0) << "the springs must have yielded";
  for (int i = 0; i < 10; ++i) a.stepper->step();
  ASSERT_GT(a.stepper->coupling().active_points(), 0u) << "the gelatin must be in contact";

  CoupledSnapshot saved;
  a.stepper->save_state(saved);
  const euler::EulerSolver euler_saved = *a.euler;
  const ByteWriter w = write_bytes(saved);
  EXPECT_EQ(std::set<std::string>(w.names.begin(), w.names.end()).size(), w.names.size())
      << "field names must be distinct";
  CoupledSnapshot read; // fresh: a field the visit misses keeps its default
  read_bytes(w.bytes, read);
  EXPECT_EQ(snapshot_difference(read, saved), "");

  Rig b = make_rig(p); // a fresh rig of the same model
  *b.euler = euler_saved;
  b.stepper->restore_state(read);
  const std::size_t eroded_at_save = a.shell->eroded_count();
  for (int i = 0; i < 40; ++i) a.stepper->step(), b.stepper->step();
  EXPECT_GT(a.shell->eroded_count(), eroded_at_save) << "more erosion after the restart";
  const End ahead = end_of(a);
  EXPECT_EQ(difference(ahead, end_of(b)), "");

  // The first rig, restored after running on, takes the same cycles again.
  *a.euler = euler_saved;
  a.stepper->restore_state(read);
  for (int i = 0; i < 40; ++i) a.stepper->step();
  EXPECT_EQ(difference(ahead, end_of(a)), "");
}

// Multi-rate (shells sub-cycled in the Euler step): the snapshot between cycles, an Euler step
// boundary, is all a restart needs; the fresh rig's next cycles are bitwise the first's.
TEST(CoupledArchive, MultiRateRestartFromBytesIsBitwise) {
  RigParams p = eroding_on_springs();
  p.coupling.max_ratio = 16;
  Rig a = make_rig(p);
  for (int i = 0; i < 400 && a.shell->eroded_count() == 0; ++i) a.stepper->step();
  ASSERT_GT(a.shell->eroded_count(), 0u) << "the plate must erode before the save";
  ASSERT_GT(a.stepper->last_substeps(), 1) << "the shells must sub-cycle";
  CoupledSnapshot saved, read;
  a.stepper->save_state(saved);
  const euler::EulerSolver euler_saved = *a.euler;
  read_bytes(write_bytes(saved).bytes, read);
  Rig b = make_rig(p);
  *b.euler = euler_saved;
  b.stepper->restore_state(read);
  for (int i = 0; i < 30; ++i) a.stepper->step(), b.stepper->step();
  EXPECT_EQ(difference(end_of(a), end_of(b)), "");
}

TEST(CoupledArchive, ReaderRefusesAnotherFieldList) {
  Rig r = make_rig(eroding_on_springs());
  for (int i = 0; i < 5; ++i) r.stepper->step();
  CoupledSnapshot saved, read;
  r.stepper->save_state(saved);
  const ByteWriter w = write_bytes(saved);
  ASSERT_NO_THROW(read_bytes(w.bytes, read));
  for (const char* name : {"shell.time", "coupling.pside", "totals.work_on_shell_J",
                           "coupling.last_dta", "coupled.support_impulse"}) {
    auto bytes = w.bytes;
    ASSERT_TRUE(archive_test::rename_field(bytes, name)) << name;
    EXPECT_THROW(read_bytes(bytes, read), std::runtime_error) << name;
  }
}

} // namespace
} // namespace si::coupling::test
