#pragma once
// Off-screen XY plots of a run's histories with VTK's charts (vtkChartXY in a vtkContextView), and
// the standard set `softimpact plot` writes. Column conventions: docs/results.md.
#include "core/history.hpp"
#include "io/case/data_dir.hpp"
#include "io/results/results_reader.hpp"
#include "render/renderer.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace si::render {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::array<double, 3> colour{0, 0, 0};
  bool points = false; ///< markers instead of a line (reference data)
};

/// x_label / y_label name the quantities. With x_unit / y_unit set (an SI unit: "s", "N", "Pa",
/// "J", "m"), the series are in that unit and the axis shows it with the prefix the data call for
/// ("time [ms]", "force [kN]"); without, the label is shown as it is. Ticks are round either way.
struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::string x_unit = {}, y_unit = {};
};

/// Needs an X display (use DisplayGuard). Throws std::invalid_argument for a spec with no data.
Image render_plot(const PlotSpec& spec, int width = 1000, int height = 650);

/// render_plot, and where it drew the legend: x0, y0, x1, y1 in pixels, top-left origin (one row
/// per series, top to bottom, in spec order).
struct RenderedPlot {
  Image image;
  std::array<int, 4> legend_box{0, 0, 0, 0};
};
RenderedPlot render_plot_with_legend(const PlotSpec& spec, int width = 1000, int height = 650);

/// The same chart as SVG (vtkSVGExporter; text kept as <text>). Throws std::runtime_error.
void write_plot_svg(const PlotSpec& spec, const std::filesystem::path& svg, int width = 1000,
                    int height = 650);
/// The chart's data as CSV in the spec's units: one x column and a column per series when the
/// series share their x values, else "series,x,y" rows. Throws std::runtime_error.
void write_plot_csv(const PlotSpec& spec, const std::filesystem::path& csv);

/// Line colours (matplotlib's tab10), cycled.
std::array<double, 3> series_colour(std::size_t i);

/// The plots of a run, as (file stem, spec): "force" (wall_force / contact_force vs time),
/// "reactions" (reaction_*), the energy balance one chart per term, "energy_kinetic",
/// "energy_internal", "energy_damage", "energy_hourglass", "energy_coupling", "energy_springs",
/// "energy_boundary", "energy_total", "energy_error" (energy_error_rel in %; see energy_chart),
/// and "pressure_normalized" (P_N vs t_N with Wilbeck's theory at 10 % porosity for the case's
/// velocity, read from `reference_csv`). A plot whose columns are absent is left out.
std::vector<std::pair<std::string, PlotSpec>>
run_plots(const History& h, const io::RunInfo& info,
          const std::filesystem::path& reference_csv = io::data_dir() / "reference" /
                                                       "wilbeck-theory.csv");

/// One run for compare_plots: its label (`softimpact plot` uses the folder name) and histories.
struct LabelledHistory {
  std::string label;
  History history;
};

/// Several runs on common axes (the paper's Figs. 11 and 12 put the plate and the half-ring
/// side by side): "compare_force" (each run's contact_force or wall_force vs time) and
/// "compare_reactions" (each run's reaction_* columns but reaction_edge_all, the sum). A plot
/// that no run has columns for is left out.
std::vector<std::pair<std::string, PlotSpec>>
compare_plots(const std::vector<LabelledHistory>& runs);

} // namespace si::render
