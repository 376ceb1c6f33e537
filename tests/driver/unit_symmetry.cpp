// Symmetric coupled models (euler.symmetry = "half" / "quarter" on a centre impact): the modelled
// part with mirror planes gives the whole target's answer. Tiny runs (about a second each) of the
// whole plate and its quarter are compared on whole-target values (docs/coupling.md, "Symmetry").
#include "core/error.hpp"
#include "driver/run.hpp"
#include "meshing/targets.hpp"
#include "shell/shell_solver.hpp"
#include "support_tiny_case.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <variant>

namespace si::driver {
namespace {

double num(const RunSummary& s, const std::string& key) {
  return test::summary_number(s, key);
}

RunResult run(Case c, Symmetry sym, double precut_radius_m = 0) {
  c.euler.symmetry = sym;
  RunObserver obs;
  CoupledRunOptions o;
  o.write_files = false;
  o.precut_hole_radius_m = precut_radius_m;
  return run_coupled_case(c, {}, obs, o);
}

double rel(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

double history_max(const RunResult& r, const char* col) {
  const auto* c = r.history.find(col);
  if (!c) {
    ADD_FAILURE() << "no column " << col;
    return 0;
  }
  double m = 0;
  for (double v : c->values) m = std::max(m, std::abs(v));
  return m;
}

// An intact 3.2 mm plate at 60 m/s (no erosion), fixed edges and per-node springs in x, y, z (a
// node on a symmetry plane takes half its spring): the quarter and the half give the whole
// plate's impulse, mean force, peak edge reaction, edge-node reaction and shell energy.
TEST(Symmetry, QuarterAndHalfPlatesGiveTheWholePlatesAnswer) {
  for (const BoundaryKind bk : {BoundaryKind::fixed, BoundaryKind::springs}) {
    Case c = test::tiny_plate_case();
    c.run.end_rule = EndRule::fixed;
    c.run.end_time_s = 6e-4;
    c.projectile.velocity_m_s = 60;
    c.target.boundary = bk;
    c.target.springs.stiffness_N_m = 2e6;
    c.target.springs.yield_force_N = 300;
    c.target.springs.directions = "xyz";
    const RunResult w = run(c, Symmetry::none);
    ASSERT_TRUE(w.completed);
    ASSERT_EQ(num(w.summary, "eroded_elements"), 0.0);
    for (const Symmetry s : {Symmetry::quarter, Symmetry::half}) {
      const RunResult q = run(c, s);
      const std::string tag = std::string(bk == BoundaryKind::fixed ? "fixed " : "springs ") +
                              (s == Symmetry::quarter ? "quarter" : "half");
      ASSERT_TRUE(q.completed) << tag;
      const double share = s == Symmetry::quarter ? 4.0 : 2.0;
      EXPECT_EQ(num(q.summary, "model.symmetry_factor"), share) << tag;
      EXPECT_EQ(num(q.summary, "shell.elements") * share, num(w.summary, "shell.elements"));
      EXPECT_LT(rel(num(q.summary, "projectile.mass_kg"), num(w.summary, "projectile.mass_kg")),
                1e-12)
          << tag;
      EXPECT_LT(rel(num(q.summary, "energy.initial_J"), num(w.summary, "energy.initial_J")), 1e-12)
          << tag;
      EXPECT_LT(rel(num(q.summary, "impulse.N_s"), num(w.summary, "impulse.N_s")), 0.02) << tag;
      EXPECT_LT(rel(num(q.summary, "force.mean_N"), num(w.summary, "force.mean_N")), 0.03) << tag;
      EXPECT_LT(rel(history_max(q, "reaction_edge_all"), history_max(w, "reaction_edge_all")), 0.03)
          << tag;
      EXPECT_LT(
          rel(history_max(q, "energy_shell_internal"), history_max(w, "energy_shell_internal")),
          0.03)
          << tag;
      EXPECT_LT(rel(history_max(q, "reaction_probe_near"), history_max(w, "reaction_probe_near")),
                0.05)
          << tag;
      EXPECT_LT(std::abs(num(q.summary, "energy.error_rel")), 1e-3) << tag;
    }
  }
}

// A pre-cut central hole (4 x 4 elements) on the quarter: one hole of the whole plate's area,
// penetrated like the whole plate.
TEST(Symmetry, QuarterHoleIsTheWholePlatesHole) {
  Case c = test::tiny_plate_case();
  c.run.end_rule = EndRule::momentum;
  c.projectile.velocity_m_s = 100;
  const RunResult w = run(c, Symmetry::none, 0.045);
  const RunResult q = run(c, Symmetry::quarter, 0.045);
  ASSERT_TRUE(w.completed && q.completed);
  EXPECT_EQ(num(q.summary, "penetrated"), 1.0);
  EXPECT_EQ(num(q.summary, "hole.clusters"), 1.0);
  EXPECT_EQ(num(q.summary, "hole.largest_elements"), num(w.summary, "hole.largest_elements"));
  EXPECT_NEAR(num(q.summary, "hole.area_m2"), num(w.summary, "hole.area_m2"), 1e-12);
  EXPECT_EQ(num(q.summary, "eroded_elements"), num(w.summary, "eroded_elements"));
  EXPECT_LT(std::abs(num(q.summary, "penetration.mass_through_fraction") -
                     num(w.summary, "penetration.mass_through_fraction")),
            0.02);
  EXPECT_LT(rel(num(q.summary, "penetration.residual_velocity_m_s"),
                num(w.summary, "penetration.residual_velocity_m_s")),
            0.03);
}

// Clusters on a quarter: one touching both planes stands for 4 of itself (one hole); one away
// from the planes has 4 copies.
TEST(Symmetry, ClustersCountTheirMirrorImages) {
  TargetConfig t;
  t.kind = TargetKind::plate;
  t.side_m = 0.8;
  t.elements_per_side = 8; // quarter: 4 x 4 of 0.1 m
  const ShellMesh mesh = meshing::make_target(t, Symmetry::quarter);
  shell::ShellSection sec;
  sec.layer_angles_deg = {0};
  shell::ShellMaterial mat;
  shell::ShellSolver s(mesh, sec, mat, {});
  ASSERT_EQ(s.num_elements(), 16u);
  const auto at = [&](double x, double y) {
    for (std::size_t e = 0; e < 16; ++e) {
      double cx = 0, cy = 0;
      for (int n : s.quads()[e]) cx += 0.25 * s.initial_x()[n], cy += 0.25 * s.initial_y()[n];
      if (std::abs(cx - x) < 1e-9 && std::abs(cy - y) < 1e-9) return e;
    }
    return std::size_t{99};
  };
  s.erode_element(at(0.05, 0.05)); // the corner element at the centre of the plate
  HoleStats h = eroded_clusters(s, {true, true});
  EXPECT_EQ(h.clusters, 1);
  EXPECT_EQ(h.largest_elements, 4);
  EXPECT_NEAR(h.area_m2, 0.04, 1e-12);
  s.erode_element(at(0.25, 0.05)); // on the y = 0 plane only, apart from the first
  s.erode_element(at(0.35, 0.35)); // away from both planes
  h = eroded_clusters(s, {true, true});
  EXPECT_EQ(h.clusters, 1 + 2 + 4);
  EXPECT_EQ(h.largest_elements, 4);
  EXPECT_NEAR(h.area_m2, 12 * 0.01, 1e-12);
  EXPECT_EQ(eroded_clusters(s).clusters, 3); // without planes: the model's own clusters
}

TEST(Symmetry, OffCentreImpactAndOddMeshesAreRefused) {
  Case c = test::tiny_plate_case();
  c.euler.symmetry = Symmetry::quarter;
  c.projectile.aim_point_m = {0.0, 0.02};
  EXPECT_THROW(symmetry_planes(c), InputError);
  c.euler.symmetry = Symmetry::half; // the y offset is in the x = 0 plane: fine for half
  EXPECT_NO_THROW(symmetry_planes(c));
  c = test::tiny_plate_case();
  c.target.elements_per_side = 11;
  try {
    run(c, Symmetry::quarter);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "euler.symmetry");
  }
}

} // namespace
} // namespace si::driver
