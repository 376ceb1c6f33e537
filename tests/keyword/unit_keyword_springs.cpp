// The edge springs written as discrete elements follow the shell solver's rule
// (solver/shell/shell_springs.cpp): on a plate, one spring per edge node along the edge's normal in
// the plate's plane, two at a corner; per-node values halved on a mirror plane.
#include "keyword/springs.hpp"
#include "meshing/targets.hpp"
#include "support_keyword.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <map>

namespace si::keyword {
namespace {

TEST(KeywordSprings, OnAPlateEachEdgeNodeGetsItsEdgeNormalAndCornersTwo) {
  const Case c = test::shipped_case("plate_springs_154_coarse");
  const ShellMesh mesh = meshing::make_target(c.target, Symmetry::none);
  const auto springs = ground_springs(mesh, {false, false}, c.target.springs);
  const int n = c.target.elements_per_side;
  ASSERT_EQ(springs.size(), static_cast<std::size_t>(4 * n + 4)); // 4n edge nodes, 4 corners
  std::map<int, int> per_node;
  const double half = 0.5 * c.target.side_m;
  for (const auto& s : springs) {
    ++per_node[s.node];
    const double x = mesh.x[s.node], y = mesh.y[s.node];
    // Along the edge's normal (either sense: the spring acts both ways): x on an x edge.
    const bool on_x = std::abs(std::abs(x) - half) < 1e-9,
               on_y = std::abs(std::abs(y) - half) < 1e-9;
    const bool along_x = std::abs(s.dir[0]) == 1 && s.dir[1] == 0 && s.dir[2] == 0;
    const bool along_y = std::abs(s.dir[1]) == 1 && s.dir[0] == 0 && s.dir[2] == 0;
    const bool ok = (along_x && on_x) || (along_y && on_y);
    EXPECT_TRUE(ok) << "node " << s.node << " at (" << x << ", " << y << ") dir (" << s.dir[0]
                    << ", " << s.dir[1] << ", " << s.dir[2] << ")";
    EXPECT_EQ(s.k, c.target.springs.stiffness_N_m);
    EXPECT_EQ(s.fy, c.target.springs.yield_force_N);
  }
  int corners = 0;
  for (const auto& [node, count] : per_node) corners += count == 2;
  EXPECT_EQ(corners, 4);
}

TEST(KeywordSprings, OnAMirrorPlaneTheNodeHoldsHalfItsSpring) {
  const Case c = test::shipped_case("plate_springs_154_coarse");
  const ShellMesh mesh = meshing::make_target(c.target, Symmetry::half);
  const auto springs = ground_springs(mesh, {true, false}, c.target.springs);
  int on_plane = 0;
  for (const auto& s : springs)
    if (mesh.x[s.node] == 0.0) {
      ++on_plane;
      EXPECT_EQ(s.k, 0.5 * c.target.springs.stiffness_N_m);
      EXPECT_EQ(s.fy, 0.5 * c.target.springs.yield_force_N);
      EXPECT_NE(s.dir[1], 0.0); // the y edges' normal: x = 0 is not a clamped edge
    }
  EXPECT_EQ(on_plane, 2);
}

} // namespace
} // namespace si::keyword
