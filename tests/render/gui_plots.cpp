// Plots rendered off-screen with VTK's charts: the curve's colour is in the image, and the run's
// standard plot set picks the right columns and Wilbeck's 10 % porosity reference row.
#include "io/results/history_io.hpp"
#include "render/plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <regex>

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
            (std::vector<std::string>{"force", "reactions", "energy_kinetic", "energy_internal",
                                      "energy_total", "pressure_normalized"}));
  const PlotSpec& pn = plots.back().second;
  ASSERT_EQ(pn.series.size(), 2u);
  const Series& ref = pn.series[1];
  EXPECT_TRUE(ref.points);
  // 117 m/s, 10 % porosity row: P_N peak 15.14; plateau P_stag / (0.5 rho0 V0^2) = 6.502e6 / ...
  EXPECT_DOUBLE_EQ(ref.y.front(), 15.14);
  EXPECT_NEAR(ref.y[5], 6.502e6 / (0.5 * 950 * 117.0 * 117.0), 1e-12);
  EXPECT_EQ(ref.x.back(), 1.0);
  // The energy balance, one chart per term: energy_kinetic, energy_internal, energy_total.
  for (int i : {2, 3, 4}) EXPECT_EQ(plots[static_cast<std::size_t>(i)].second.series.size(), 1u);
  EXPECT_EQ(plots[2].second.series[0].label, "kinetic");
  EXPECT_EQ(plots[2].second.y_unit, "J");
  EXPECT_NEAR(plots[0].second.series[0].x.back(), 1.2e-3, 1e-15); // s, shown in ms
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
  EXPECT_NEAR(f.series[1].y[25], 22.0e3 * std::sin(1.5e3 * 5e-4), 1e-9); // N, shown in kN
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

namespace {

/// Dark grey pixels (legend and axis text is black; no series colour is this dark and grey).
int dark_pixels(const Image& im, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) {
      const auto* p = im.rgba.data() + 4 * (static_cast<std::size_t>(y) * im.width + x);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      n += hi < 90 && hi - lo < 25;
    }
  return n;
}

History balance_history() {
  History h;
  for (const char* c : {"time", "energy_shell_kinetic", "energy_euler_kinetic",
                        "energy_shell_internal", "energy_shell_eroded", "energy_error_rel"})
    h.add_column(c, "J");
  for (int i = 0; i <= 100; ++i) {
    const double t = 2e-3 * i / 100.0, a = i / 100.0;
    h.append({t, 40.0 * a, 3178.0 * (1 - a), 900.0 * a * a, 12.0 * a, 1e-4 * a});
  }
  return h;
}

} // namespace

// Each legend entry's name is drawn: every row of the legend box has dark text pixels, and the
// rows are blank when the series have empty names (the test would see blank squares).
TEST_F(Plots, EveryLegendEntryShowsItsName) {
  io::RunInfo info;
  info.case_name = "balance";
  const auto plots = run_plots(balance_history(), info);
  const auto kinetic = std::find_if(plots.begin(), plots.end(),
                                    [](const auto& p) { return p.first == "energy_kinetic"; });
  ASSERT_NE(kinetic, plots.end());
  PlotSpec spec = kinetic->second;
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_EQ(spec.series[0].label, "shell");
  EXPECT_EQ(spec.series[1].label, "euler");
  spec.series[0].label = "shell kinetic energy";
  const RenderedPlot r = render_plot_with_legend(spec, 900, 600);
  const auto [x0, y0, x1, y1] = r.legend_box;
  ASSERT_GT(x1 - x0, 40);
  ASSERT_GT(y1 - y0, 20);
  const int rows = static_cast<int>(spec.series.size());
  for (int k = 0; k < rows; ++k) {
    const int top = y0 + (y1 - y0) * k / rows, bottom = y0 + (y1 - y0) * (k + 1) / rows;
    EXPECT_GT(dark_pixels(r.image, x0 + 3, std::max(top, y0 + 3), x1 - 3, std::min(bottom, y1 - 3)),
              20)
        << spec.series[k].label;
  }
  // Every chart of the set: each legend row has text.
  for (const auto& [stem, p] : plots) {
    const RenderedPlot each = render_plot_with_legend(p, 900, 600);
    const auto [ex0, ey0, ex1, ey1] = each.legend_box;
    const int n = static_cast<int>(p.series.size());
    ASSERT_GT(ey1 - ey0, 6 * n) << stem;
    for (int k = 0; k < n; ++k) {
      const int top = ey0 + (ey1 - ey0) * k / n, bottom = ey0 + (ey1 - ey0) * (k + 1) / n;
      EXPECT_GT(dark_pixels(each.image, ex0 + 3, std::max(top, ey0 + 3), ex1 - 3,
                            std::min(bottom, ey1 - 3)),
                20)
          << stem << ": " << p.series[static_cast<std::size_t>(k)].label;
    }
  }
  // With blank names the legend box holds no text.
  PlotSpec blank = spec;
  for (auto& s : blank.series) s.label = " ";
  const RenderedPlot b = render_plot_with_legend(blank, 900, 600);
  const auto dir = std::filesystem::path(SI_BINARY_DIR) / "test_output" / "render";
  std::filesystem::create_directories(dir);
  r.image.save_png((dir / "plot_legend.png").string());
  b.image.save_png((dir / "plot_legend_blank.png").string());
  const auto [bx0, by0, bx1, by1] = b.legend_box; // inside its frame
  EXPECT_LT(dark_pixels(b.image, bx0 + 3, by0 + 3, bx1 - 3, by1 - 3), 5);
}

TEST_F(Plots, AxesShowPrefixedUnitsOnRoundTicksAndTheChartExportsToSvgAndCsv) {
  History h;
  h.add_column("time", "s");
  h.add_column("wall_force", "N");
  for (int i = 0; i <= 50; ++i) h.append({2.1e-3 * i / 50, 351976.1 * std::sin(0.06 * i)});
  io::RunInfo info;
  info.case_name = "units";
  const auto plots = run_plots(h, info);
  ASSERT_EQ(plots.front().first, "force");
  const auto dir = std::filesystem::path(SI_BINARY_DIR) / "test_output" / "render";
  std::filesystem::create_directories(dir);
  write_plot_svg(plots.front().second, dir / "plot_units.svg", 800, 500);
  std::ifstream in(dir / "plot_units.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("force [kN]"), std::string::npos);
  EXPECT_NE(svg.find("time [ms]"), std::string::npos);
  EXPECT_TRUE(std::regex_search(svg, std::regex(">\\s*400\\s*<"))) << "a round tick in kN";
  EXPECT_TRUE(std::regex_search(svg, std::regex(">\\s*1\\.5\\s*<"))) << "a round tick in ms";
  EXPECT_NE(svg.find("wall_force"), std::string::npos) << "the legend's name";
  EXPECT_EQ(svg.find("351976"), std::string::npos);
  write_plot_csv(plots.front().second, dir / "plot_units.csv");
  const History csv = io::read_history_csv(dir / "plot_units.csv");
  ASSERT_EQ(csv.columns().size(), 2u);
  EXPECT_EQ(csv.columns()[0].name + " [" + csv.columns()[0].unit + "]", "time [s]");
  EXPECT_EQ(csv.columns()[1].name + " [" + csv.columns()[1].unit + "]", "wall_force [N]");
  ASSERT_EQ(csv.rows(), 51u);
  EXPECT_NEAR(csv.columns()[1].values[50], 351976.1 * std::sin(3.0), 1e-4); // N, 10 digits
}
