// visit_fields of ShellSnapshot (core/archive.hpp) through the test archive: a damaged, eroding
// plate on yielding springs is saved, written to bytes, read into a fresh snapshot and restored
// into a fresh solver of the same model; the next steps of both are bitwise equal. A buffer whose
// field list differs (a name, a length) is refused.
#include "shell/shell_solver.hpp"
#include "support_archive.hpp"
#include "support_shell.hpp"
#include "support_state.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

namespace si::shell::test {
namespace {

using archive_test::ByteWriter;
using archive_test::read_bytes;
using archive_test::write_bytes;

/// Steps `s` until elements have eroded (at most 3000 steps), then 20 more.
void run_into_erosion(ShellSolver& s) {
  for (int i = 0; i < 3000 && s.eroded_count() == 0; ++i) s.step();
  for (int i = 0; i < 20; ++i) s.step();
}

void expect_restart_bitwise(bool nonlocal) {
  std::unique_ptr<ShellSolver> keep_a, keep_b;
  ShellSolver& a = damaged_plate(keep_a, nonlocal);
  run_into_erosion(a);
  ASSERT_GT(a.eroded_count(), 0u);
  double slip = 0;
  for (double v : a.state().spring_slip()) slip = std::max(slip, std::abs(v));
  ASSERT_GT(slip, 0.0) << "the springs must have yielded";
  ASSERT_EQ(a.state().fabric().eps_nl.empty(), !nonlocal);

  ShellSnapshot saved;
  a.save_state(saved);
  const ByteWriter w = write_bytes(saved);
  EXPECT_EQ(std::set<std::string>(w.names.begin(), w.names.end()).size(), w.names.size())
      << "field names must be distinct";
  ShellSnapshot read; // fresh: a field the visit misses keeps its default
  read_bytes(w.bytes, read);
  EXPECT_EQ(state_difference(read.state, saved.state), "");

  ShellSolver& b = damaged_plate(keep_b, nonlocal); // a fresh solver of the same model
  b.restore_state(read);
  for (int i = 0; i < 60; ++i) a.step(), b.step();
  EXPECT_EQ(state_difference(a.state(), b.state()), "");
  EXPECT_EQ(a.eroded_count(), b.eroded_count());

  ShellSnapshot ahead; // the first solver, restored after running on, takes the same steps again
  a.save_state(ahead);
  a.restore_state(read);
  for (int i = 0; i < 60; ++i) a.step();
  EXPECT_EQ(state_difference(a.state(), ahead.state), "");
}

TEST(ShellArchive, RestartFromBytesIsBitwiseWithErosionAndSprings) {
  expect_restart_bitwise(false);
}

TEST(ShellArchive, RestartFromBytesIsBitwiseWithNonlocalErosion) {
  expect_restart_bitwise(true);
}

TEST(ShellArchive, ReaderRefusesAnotherFieldList) {
  std::unique_ptr<ShellSolver> keep;
  ShellSolver& s = damaged_plate(keep, true);
  for (int i = 0; i < 5; ++i) s.step();
  ShellSnapshot saved, read;
  s.save_state(saved);
  const ByteWriter w = write_bytes(saved);
  ASSERT_EQ(w.names.front(), "shell.nodes");
  ASSERT_NO_THROW(read_bytes(w.bytes, read));
  for (const char* name :
       {"shell.nodes", "shell.flag_block", "fabric.eps_nl", "energies.eroded", "shell.started"}) {
    auto bytes = w.bytes;
    ASSERT_TRUE(archive_test::rename_field(bytes, name)) << name;
    EXPECT_THROW(read_bytes(bytes, read), std::runtime_error) << name;
  }
  auto cut = w.bytes;
  cut.resize(cut.size() - 1);
  EXPECT_THROW(read_bytes(cut, read), std::runtime_error);
  // Sizes that do not fit the blocks (another model's header): refused on reading.
  auto other = w.bytes;
  const std::ptrdiff_t at = archive_test::field_offset(other, "shell.springs");
  ASSERT_GE(at, 0);
  std::uint64_t springs = 0;
  std::memcpy(&springs, other.data() + at, sizeof springs);
  springs += 1000;
  std::memcpy(other.data() + at, &springs, sizeof springs);
  EXPECT_THROW(read_bytes(other, read), std::runtime_error);
}

} // namespace
} // namespace si::shell::test
