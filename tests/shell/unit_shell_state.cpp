// save_state / restore_state: k steps, save, n steps (recorded), restore, the same n steps again
// must give the same state bitwise: positions, velocities, forces, strains, damage, erosion,
// springs, energies, clock.
#include "core/history.hpp"
#include "shell/shell_solver.hpp"
#include "support_shell.hpp"
#include "support_state.hpp"

#include <gtest/gtest.h>
#include <span>
#include <stdexcept>
#include <string>

using namespace si;
using namespace si::shell;
using si::shell::test::damaged_plate;
using si::shell::test::same_bits;
using si::shell::test::state_difference;

namespace {

/// n steps, then the state and the history rows of each step.
struct Record {
  ShellSnapshot end;
  std::vector<std::vector<double>> rows;
};
Record run(ShellSolver& s, int n) {
  History h;
  s.add_history_columns(h);
  for (int i = 0; i < n; ++i) {
    s.step();
    s.record_history(h);
  }
  Record r;
  s.save_state(r.end);
  for (const auto& c : h.columns()) r.rows.push_back(c.values);
  return r;
}

void expect_redo_bitwise(ShellSolver& s, int n) {
  ShellSnapshot snap;
  s.save_state(snap);
  const Record first = run(s, n);
  s.restore_state(snap);
  EXPECT_EQ(state_difference(s.state(), snap.state), "");
  const Record again = run(s, n);
  EXPECT_EQ(state_difference(first.end.state, again.end.state), "");
  ASSERT_EQ(first.rows.size(), again.rows.size());
  for (std::size_t c = 0; c < first.rows.size(); ++c)
    EXPECT_TRUE(same_bits(first.rows[c], again.rows[c])) << "history column " << c;
}

TEST(ShellState, RestoreRedoesStepsBitwiseWithErosionAndSprings) {
  std::unique_ptr<ShellSolver> keep;
  ShellSolver& s = damaged_plate(keep, false);
  for (int i = 0; i < 3000 && s.eroded_count() == 0; ++i) s.step();
  ASSERT_GT(s.eroded_count(), 0u) << "the set-up must erode before the save";
  for (int i = 0; i < 20; ++i) s.step();
  double slip = 0, damage = 0;
  for (double v : s.state().spring_slip()) slip = std::max(slip, std::abs(v));
  for (double v : s.state().fabric().wa) damage = std::max(damage, v);
  ASSERT_GT(slip, 0.0) << "the springs must have yielded";
  ASSERT_GT(damage, 0.5);
  const std::size_t eroded_at_save = s.eroded_count();
  expect_redo_bitwise(s, 60);
  RecordProperty("eroded_at_save", std::to_string(eroded_at_save));
  RecordProperty("eroded_after", std::to_string(s.eroded_count()));
}

TEST(ShellState, RestoreRedoesStepsBitwiseWithNonlocalErosion) {
  std::unique_ptr<ShellSolver> keep;
  ShellSolver& s = damaged_plate(keep, true);
  for (int i = 0; i < 200; ++i) s.step();
  expect_redo_bitwise(s, 40);
}

TEST(ShellState, RestoreRedoesStepsBitwiseFromTheStart) {
  // Before the first step (accumulators not yet set up) with an elastic eroding material.
  ShellMesh mesh = structured_rectangle(0, 0, 0.2, 0.1, 8, 4);
  ShellMaterial mat = test::isotropic(2.0e11, 0.3, 7800.0);
  mat.elastic.erosion_strain = 2e-3;
  ShellOptions opt;
  opt.kinetic_damping = true;
  ShellSolver s(mesh, test::single_layer(0.002, 3), mat, opt);
  s.prescribe_velocity("pull", mesh.find_set("edge_xmax")->nodes, dof_x, {20.0, 0, 0, 0, 0, 0},
                       {{0.0, 0.0}, {1e-5, 1.0}});
  s.fix("hold", mesh.find_set("edge_xmin")->nodes, dof_all);
  s.add_nodal_force(5, {0, 0, -100.0}, 1e-5);
  expect_redo_bitwise(s, 300);
  EXPECT_GT(s.eroded_count(), 0u);
}

TEST(ShellState, RestoreRejectsASnapshotOfAnotherModel) {
  ShellSolver a(structured_rectangle(0, 0, 0.1, 0.1, 2, 2), test::single_layer(0.002, 2),
                test::isotropic(2.0e11, 0.3, 7800.0));
  ShellSolver b(structured_rectangle(0, 0, 0.1, 0.1, 3, 2), test::single_layer(0.002, 2),
                test::isotropic(2.0e11, 0.3, 7800.0));
  ShellSnapshot snap;
  a.save_state(snap);
  EXPECT_THROW(b.restore_state(snap), std::invalid_argument);
  a.add_springs("edge", structured_rectangle(0, 0, 0.1, 0.1, 2, 2).find_set("edge_xmin")->nodes,
                SpringConfig{});
  EXPECT_THROW(a.restore_state(snap), std::invalid_argument); // taken before the springs
}

} // namespace
