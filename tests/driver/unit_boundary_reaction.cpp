// The boundary force the paper's Fig. 12 plots is "in the plane of the composite and normal to the
// boundary": the probe nodes' reactions are resolved along the boundary's outward in-plane normal
// (driver/observables.hpp, boundary_normal), on the plate's straight edge, on the half-ring's
// curved edge and on a symmetry plane, where the quarter's own elements alone would tilt it.
#include "driver/model.hpp"
#include "driver/observables.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "shell/shell_solver.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace si::driver {
namespace {

namespace fs = std::filesystem;

Case shipped(const char* name) {
  return io::load_case(fs::path(SI_RESOURCE_DIR) / "cases" / (std::string(name) + ".toml"));
}

struct Quiet : RunObserver {};

CoupledModel model(Case c, Symmetry sym) {
  c.euler.symmetry = sym;
  Quiet obs;
  return make_coupled_model(c, CoupledRunOptions{}, obs);
}

std::array<double, 3> node(const CoupledModel& m, int n) {
  const auto& s = *m.shell;
  const auto i = static_cast<std::size_t>(n);
  return {s.initial_x()[i], s.initial_y()[i], s.initial_z()[i]};
}

// The plate's mid-edge node lies on x = +L/2 or y = +L/2 (or the negative sides): its normal is
// that axis, pointing away from the centre, whole or quarter. Without the symmetry-plane rule
// the quarter's node (on y = 0) would get the diagonal (0.707, -0.707, 0).
TEST(BoundaryReaction, PlateMidEdgeNormalIsTheEdgesOutwardAxis) {
  for (const Symmetry sym : {Symmetry::none, Symmetry::quarter}) {
    const CoupledModel m = model(shipped("plate_154_coarse"), sym);
    ASSERT_GE(m.probe_mid, 0);
    const auto p = node(m, m.probe_mid);
    const auto& nrm = m.probe_normal[2];
    const int axis = std::abs(p[0]) > std::abs(p[1]) ? 0 : 1;
    EXPECT_NEAR(nrm[axis], p[axis] > 0 ? 1.0 : -1.0, 1e-9) << "symmetry " << static_cast<int>(sym);
    EXPECT_NEAR(nrm[1 - axis], 0.0, 1e-9);
    EXPECT_NEAR(nrm[2], 0.0, 1e-9);
  }
}

// The half-ring's node nearest the impact lies on a curved edge (y = +-W/2): the in-plane normal
// there is the axial direction, orthogonal to the shell's radial normal.
TEST(BoundaryReaction, HalfRingNearNodeNormalIsAxial) {
  const Case c = shipped("halfring_center_134_coarse");
  const CoupledModel m = model(c, Symmetry::none);
  ASSERT_GE(m.probe_near, 0);
  const auto p = node(m, m.probe_near);
  EXPECT_NEAR(std::abs(p[1]), 0.5 * c.target.width_m, 1e-9);
  const auto& nrm = m.probe_normal[0];
  EXPECT_NEAR(nrm[1], p[1] > 0 ? 1.0 : -1.0, 1e-9);
  EXPECT_NEAR(std::hypot(nrm[0], nrm[2]), 0.0, 1e-9);
}

// A coarse plate run: the mid-edge reaction along the normal is the membrane pull of the
// deflected plate (positive: the support pulls outward), never more than the node's whole support
// force, and the quarter gives the whole plate's value.
TEST(BoundaryReaction, MidEdgeReactionIsTensionAndQuarterMatchesWhole) {
  Case c = shipped("plate_154_coarse");
  c.run.end_rule = EndRule::fixed;
  c.run.end_time_s = 6e-4;
  c.projectile.velocity_m_s = 100;
  double peak[2] = {0, 0};
  int k = 0;
  for (const Symmetry sym : {Symmetry::none, Symmetry::quarter}) {
    c.euler.symmetry = sym;
    Quiet obs;
    CoupledRunOptions o;
    o.write_files = false;
    const RunResult r = run_coupled_case(c, {}, obs, o);
    ASSERT_TRUE(r.completed);
    const auto* col = r.history.find("reaction_probe_edge_middle");
    ASSERT_NE(col, nullptr);
    double lo = 0, hi = 0;
    for (double v : col->values) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_GT(hi, 0.0);
    EXPECT_GT(hi, 5.0 * std::abs(lo)) << "the edge is pulled, not pushed";
    peak[k++] = hi;
  }
  EXPECT_NEAR(peak[1] / peak[0], 1.0, 0.05);
}

} // namespace
} // namespace si::driver
