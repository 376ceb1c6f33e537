// Plot over a line of an Euler grid frame: cell fields give the holding cell's value, node fields
// are interpolated trilinearly (exact for a linear field), samples outside are flagged, and bad
// fields or components are input errors that list what exists.
#include "core/error.hpp"
#include "io/results/field_line.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace si;

namespace {
// 4 x 3 x 5 cells of 1, 2, 0.5 cm from (-0.02, 0, 0.1): pressure = 1e5 (1 + i + 10 j + 100 k) per
// cell; velocity = linear in position at the nodes.
GridFrame grid() {
  GridFrame g;
  g.cells = {4, 3, 5};
  g.origin = {-0.02, 0.0, 0.1};
  g.spacing = {0.01, 0.02, 0.005};
  FieldArray p{"pressure", "Pa", 1, {}};
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) p.values.push_back(1e5 * (1 + i + 10 * j + 100 * k));
  g.cell_fields.push_back(p);
  FieldArray u{"velocity", "m/s", 3, {}};
  for (int k = 0; k <= 5; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 4; ++i) {
        const double x = g.origin[0] + i * g.spacing[0], y = g.origin[1] + j * g.spacing[1],
                     z = g.origin[2] + k * g.spacing[2];
        u.values.insert(u.values.end(), {100 * x + 3, -50 * y + 20 * z, 7 * x + 8 * y + 9 * z});
      }
  g.point_fields.push_back(u);
  return g;
}
} // namespace

TEST(FieldLine, CellFieldTakesTheHoldingCellsValue) {
  const GridFrame g = grid();
  // Along x through cell row j = 1, k = 2 (y = 0.03, z = 0.1115), past both ends of the grid;
  // the samples fall a quarter cell off the faces (no round-off ties).
  const auto p =
      io::sample_line(g, {-0.0275, 0.03, 0.1115}, {0.0325, 0.03, 0.1115}, 13, "pressure");
  ASSERT_EQ(p.value.size(), 13u);
  EXPECT_EQ(p.column, "pressure");
  EXPECT_EQ(p.unit, "Pa");
  EXPECT_NEAR(p.arc_m.back(), 0.06, 1e-15);
  int inside = 0;
  for (std::size_t s = 0; s < 13; ++s) {
    const double x = p.x_m[s];
    if (x < -0.02 || x > 0.02) {
      EXPECT_EQ(p.valid[s], 0) << x;
      continue;
    }
    ++inside;
    EXPECT_EQ(p.valid[s], 1) << x;
    const int i = static_cast<int>(std::floor((x + 0.02) / 0.01));
    EXPECT_DOUBLE_EQ(p.value[s], 1e5 * (1 + i + 10 * 1 + 100 * 2)) << "x = " << x;
  }
  EXPECT_EQ(inside, 8); // x = -0.0175 .. 0.0175 in steps of 0.005
}

TEST(FieldLine, NodeFieldIsInterpolatedExactlyForALinearField) {
  const GridFrame g = grid();
  const std::array<double, 3> a{-0.019, 0.001, 0.101}, b{0.017, 0.058, 0.124};
  for (int c : {0, 1, 2, -1}) {
    const auto p = io::sample_line(g, a, b, 21, "velocity", c);
    for (std::size_t s = 0; s < p.value.size(); ++s) {
      ASSERT_EQ(p.valid[s], 1);
      const double x = p.x_m[s], y = p.y_m[s], z = p.z_m[s];
      const double u[3] = {100 * x + 3, -50 * y + 20 * z, 7 * x + 8 * y + 9 * z};
      const double want = c >= 0 ? u[c] : std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      EXPECT_NEAR(p.value[s], want, 1e-12) << "component " << c << ", sample " << s;
    }
  }
  EXPECT_EQ(io::sample_line(g, a, b, 5, "velocity", 2).column, "velocity_z");
  EXPECT_EQ(io::sample_line(g, a, b, 5, "velocity").column, "velocity_mag");
}

TEST(FieldLine, BadInputNamesWhatExists) {
  const GridFrame g = grid();
  try {
    io::sample_line(g, {0, 0, 0.1}, {0, 0, 0.12}, 5, "densty", -1, "euler_0003.vti");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("euler_0003.vti"), std::string::npos) << w;
    EXPECT_NE(w.find("densty"), std::string::npos) << w;
    EXPECT_NE(w.find("pressure, velocity"), std::string::npos) << w;
  }
  EXPECT_THROW(io::sample_line(g, {0, 0, 0.1}, {0, 0, 0.12}, 5, "velocity", 3), InputError);
  EXPECT_THROW(io::sample_line(g, {0, 0, 0.1}, {0, 0, 0.12}, 5, "pressure", 1), InputError);
  EXPECT_THROW(io::sample_line(g, {0, 0, 0.1}, {0, 0, 0.12}, 1, "pressure"), InputError);
  const auto h = io::sample_line(g, {0, 0, 0.1}, {0, 0, 0.12}, 5, "pressure").to_history();
  EXPECT_EQ(h.columns().size(), 6u);
}
