// Plots rendered off-screen with VTK's charts: the curve's colour is in the image, and the run's
// standard plot set picks the right columns and Wilbeck's 10 % porosity reference row.
#include "render/plots.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace si;
using namespace si::render;

namespace {

int count_near(const Image& im, const std::array<double, 3>& c, int tol) {
  int n = 0;
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
    int d = 0;
    for (int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(im.rgba[i + k] - static_cast<int>(std::lround(255 * c[k]))));
    n += d <= tol;
  }
  return n;
}

History synthetic_history() {
  History h;
  for (const char* c : {"time", "wall_force", "t_N", "P_N", "reaction_edge_x", "energy_kinetic",
                        "energy_internal", "energy_total"})
    h.add_column(c, "1");
  const double v0 = 117.0, l = 0.127;
  for (int i = 0; i <= 200; ++i) {
    const double t = 1.2e-3 * i / 200.0, tn = t * v0 / l;
    const double pn = tn < 1 ? 1.0 + 14.0 * std::exp(-tn / 0.02) : 0.0;
    const double ke = 3178.0 * std::max(0.0, 1.0 - tn);
    h.append({t, 5e4 * pn / 15.0, tn, pn, 1e3 * std::sin(1e4 * t), ke, 3178.0 - ke, 3178.0});
  }
  return h;
}

} // namespace

class Plots : public ::testing::Test {
protected:
  static void SetUpTestSuite() { guard_ = new DisplayGuard(); }
  static void TearDownTestSuite() {
    delete guard_;
    guard_ = nullptr;
  }
  static DisplayGuard* guard_;
};
DisplayGuard* Plots::guard_ = nullptr;

TEST_F(Plots, CurveColourIsInTheImage) {
  PlotSpec spec{"sine", "time (ms)", "force (kN)", {}};
  Series s{"sin", {}, {}, series_colour(3), false};
  for (int i = 0; i < 100; ++i) {
    s.x.push_back(0.01 * i);
    s.y.push_back(std::sin(0.1 * i));
  }
  const Image empty =
      render_plot({"sine", "x", "y", {Series{"none", {0.0}, {0.0}, {0, 0, 0}}}}, 800, 500);
  spec.series.push_back(s);
  const Image im = render_plot(spec, 800, 500);
  ASSERT_EQ(im.width, 800);
  ASSERT_EQ(im.height, 500);
  EXPECT_GT(count_near(im, series_colour(3), 30), 400);
  EXPECT_LT(count_near(empty, series_colour(3), 30), 5);
  const auto dir = std::filesystem::path(SI_BINARY_DIR) / "test_output" / "render";
  std::filesystem::create_directories(dir);
  im.save_png((dir / "plot_sine.png").string());
  EXPECT_GT(std::filesystem::file_size(dir / "plot_sine.png"), 1000u);
  EXPECT_THROW(render_plot(PlotSpec{"none", "x", "y", {}}), std::invalid_argument);
}

TEST_F(Plots, RunPlotSetWithWilbeckReference) {
  io::RunInfo info;
  info.case_name = "wilbeck_117";
  info.velocity_m_s = 117.0;
  const auto plots = run_plots(synthetic_history(), info);
  std::vector<std::string> names;
  for (const auto& p : plots) names.push_back(p.first);
  EXPECT_EQ(names,
            (std::vector<std::string>{"force", "reactions", "energy", "pressure_normalized"}));
  const PlotSpec& pn = plots.back().second;
  ASSERT_EQ(pn.series.size(), 2u);
  const Series& ref = pn.series[1];
  EXPECT_TRUE(ref.points);
  // 117 m/s, 10 % porosity row: P_N peak 15.14; plateau P_stag / (0.5 rho0 V0^2) = 6.502e6 / ...
  EXPECT_DOUBLE_EQ(ref.y.front(), 15.14);
  EXPECT_NEAR(ref.y[5], 6.502e6 / (0.5 * 950 * 117.0 * 117.0), 1e-12);
  EXPECT_EQ(ref.x.back(), 1.0);
  EXPECT_EQ(plots[2].second.series.size(), 3u); // energy_kinetic, energy_internal, energy_total
  EXPECT_NEAR(plots[0].second.series[0].x.back(), 1.2, 1e-12); // ms
  // ctest may run this before the test that creates the folder.
  const auto dir = std::filesystem::path(SI_BINARY_DIR) / "test_output" / "render";
  std::filesystem::create_directories(dir);
  for (const auto& [stem, spec] : plots) {
    const Image im = render_plot(spec, 900, 600);
    EXPECT_GT(count_near(im, spec.series[0].colour, 30), 150) << stem;
    im.save_png((dir / ("plot_" + stem + ".png")).string());
  }
  // No reference row for a velocity the table lacks.
  info.velocity_m_s = 123.0;
  EXPECT_EQ(run_plots(synthetic_history(), info).back().second.series.size(), 1u);
}

// Figs. 11 and 12 of the paper: two targets' forces and reactions on common axes, one series a run
// (labelled by the run), the reactions without their sum, every curve drawn in its own colour.
TEST_F(Plots, CompareRunsOnCommonAxes) {
  History plate, ring;
  plate.add_column("time", "s");
  plate.add_column("contact_force", "N");
  plate.add_column("reaction_probe_near", "N");
  plate.add_column("reaction_edge_all", "N");
  ring.add_column("time", "s");
  ring.add_column("contact_force", "N");
  ring.add_column("reaction_probe_near", "N");
  ring.add_column("reaction_probe_far", "N");
  for (int i = 0; i <= 100; ++i) {
    const double t = 2e-3 * i / 100.0;
    plate.append({t, 4.6e4 * std::sin(1.5e3 * t), 7e3 * t / 2e-3, 1e5});
    ring.append({t, 2.2e4 * std::sin(1.5e3 * t), 4e3 * t / 2e-3, 200.0});
  }
  const auto plots = compare_plots({{"plate_150", plate}, {"ring_122", ring}});
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].first, "compare_force");
  const PlotSpec& f = plots[0].second;
  ASSERT_EQ(f.series.size(), 2u);
  EXPECT_EQ(f.series[0].label, "plate_150");
  EXPECT_EQ(f.series[1].label, "ring_122");
  EXPECT_NEAR(f.series[1].y[25], 22.0 * std::sin(1.5e3 * 5e-4), 1e-12); // kN
  const PlotSpec& r = plots[1].second;
  ASSERT_EQ(r.series.size(), 3u); // plate near, ring near, ring far; no edge_all
  EXPECT_EQ(r.series[0].label, "plate_150: probe_near");
  EXPECT_EQ(r.series[2].label, "ring_122: probe_far");
  EXPECT_NE(r.series[0].colour, r.series[1].colour);
  for (const auto& [stem, spec] : plots) {
    const Image im = render_plot(spec, 900, 600);
    for (const auto& s : spec.series) EXPECT_GT(count_near(im, s.colour, 30), 100) << s.label;
  }
  EXPECT_TRUE(compare_plots({{"empty", History{}}}).empty());
}
