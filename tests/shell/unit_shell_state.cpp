// save_state / restore_state: k steps, save, n steps (recorded), restore, the same n steps again
// must give the same state bitwise: positions, velocities, forces, strains, damage, erosion,
// springs, energies, clock.
#include "core/history.hpp"
#include "shell/shell_solver.hpp"
#include "support_shell.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <span>
#include <stdexcept>
#include <string>

using namespace si;
using namespace si::shell;

namespace {

/// Bitwise equality of two contiguous ranges (vectors, spans, arrays).
template <class A, class B>
bool same_bits(const A& a, const B& b) {
  const std::span sa(a), sb(b);
  return sa.size() == sb.size() &&
         (sa.empty() || !std::memcmp(sa.data(), sb.data(), sa.size_bytes()));
}
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Every field of two states, bit for bit; names the fields that differ.
std::string state_difference(const ShellState& a, const ShellState& b) {
  std::string d;
  using Get = std::span<const double> (ShellState::*)() const;
  const std::pair<const char*, Get> fields[] = {{"x", &ShellState::x},
                                                {"y", &ShellState::y},
                                                {"z", &ShellState::z},
                                                {"vx", &ShellState::vx},
                                                {"vy", &ShellState::vy},
                                                {"vz", &ShellState::vz},
                                                {"wx", &ShellState::wx},
                                                {"wy", &ShellState::wy},
                                                {"wz", &ShellState::wz},
                                                {"internal_forces", &ShellState::internal_forces},
                                                {"external_forces", &ShellState::external_forces},
                                                {"spring_forces", &ShellState::spring_forces},
                                                {"reactions", &ShellState::reactions},
                                                {"element_forces", &ShellState::element_forces},
                                                {"element_loads", &ShellState::element_loads},
                                                {"resultants", &ShellState::resultants},
                                                {"hourglass_forces", &ShellState::hourglass_forces},
                                                {"shear_strains", &ShellState::shear_strains},
                                                {"internal_energy", &ShellState::internal_energy},
                                                {"hourglass_energy", &ShellState::hourglass_energy},
                                                {"external_work", &ShellState::external_work},
                                                {"critical_dt", &ShellState::critical_dt},
                                                {"point_strains", &ShellState::point_strains},
                                                {"spring_slip", &ShellState::spring_slip},
                                                {"spring_force", &ShellState::spring_force}};
  for (const auto& [name, get] : fields)
    if (!same_bits((a.*get)(), (b.*get)())) d += std::string(" ") + name;
  if (!same_bits(a.eroded(), b.eroded())) d += " eroded";
  if (!same_bits(a.point_failed(), b.point_failed())) d += " point_failed";
  const Fabric58State &fa = a.fabric(), &fb = b.fabric();
  const std::pair<const char*, const std::vector<double> Fabric58State::*> fabric[] = {
      {"wa", &Fabric58State::wa},         {"wb", &Fabric58State::wb},
      {"ws", &Fabric58State::ws},         {"eps_eff", &Fabric58State::eps_eff},
      {"eps_nl", &Fabric58State::eps_nl}, {"wa_t", &Fabric58State::wa_t},
      {"wa_c", &Fabric58State::wa_c},     {"wb_t", &Fabric58State::wb_t},
      {"wb_c", &Fabric58State::wb_c},     {"ka_t", &Fabric58State::ka_t},
      {"ka_c", &Fabric58State::ka_c},     {"kb_t", &Fabric58State::kb_t},
      {"kb_c", &Fabric58State::kb_c},     {"ks", &Fabric58State::ks},
      {"band", &Fabric58State::band}};
  for (const auto& [name, m] : fabric)
    if (!same_bits(fa.*m, fb.*m)) d += std::string(" fabric.") + name;
  if (!same_bits(fa.failed, fb.failed)) d += " fabric.failed";
  const double sa[] = {a.time,       a.dt_prev,     a.dt_next,           a.kinetic_prev,
                       a.acc.spring, a.acc.damping, a.acc.external_work, a.acc.initial_kinetic};
  const double sb[] = {b.time,       b.dt_prev,     b.dt_next,           b.kinetic_prev,
                       b.acc.spring, b.acc.damping, b.acc.external_work, b.acc.initial_kinetic};
  for (int i = 0; i < 8; ++i)
    if (!same_bits(sa[i], sb[i])) d += " scalar" + std::to_string(i);
  if (a.cycle != b.cycle || a.started != b.started) d += " cycle/started";
  return d;
}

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

/// A fabric plate on elastic-plastic edge springs under a strong central pressure: damage,
/// failed points, eroded elements and slipping springs within a few hundred steps.
ShellSolver& damaged_plate(std::unique_ptr<ShellSolver>& keep, bool nonlocal) {
  ShellMesh mesh = structured_rectangle(-0.05, -0.05, 0.1, 0.1, 16, 16);
  ShellSection sec;
  sec.thickness_m = 0.0032;
  sec.layer_angles_deg = {0, 60, -60};
  ShellMaterial mat;
  mat.kind = MaterialKind::fabric58;
  mat.fabric.erods = 0.06;
  ShellOptions opt;
  opt.threads = 2;
  opt.parallel_min = 0; // the threaded paths too
  opt.mass_damping_per_s = 50.0;
  if (nonlocal) opt.nonlocal_radius_m = 0.01;
  keep = std::make_unique<ShellSolver>(mesh, sec, mat, opt);
  ShellSolver& s = *keep;
  SpringConfig springs;
  springs.stiffness_N_m = 2.0e6;
  springs.yield_force_N = 200.0;
  s.add_springs("edge_all", mesh.find_set("edge_all")->nodes, springs);
  s.fix("corner", std::vector<int>{0}, dof_rotations);
  PressureLoad p;
  p.magnitude_Pa = 3.0e8;
  p.radius_m = 0.02;
  p.rise_time_s = 1e-5;
  s.add_pressure(p);
  return s;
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
