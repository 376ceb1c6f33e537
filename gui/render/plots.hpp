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

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<Series> series;
};

/// Needs an X display (use DisplayGuard). Throws std::invalid_argument for a spec with no data.
Image render_plot(const PlotSpec& spec, int width = 1000, int height = 650);

/// Line colours (matplotlib's tab10), cycled.
std::array<double, 3> series_colour(std::size_t i);

/// The plots of a run, as (file stem, spec): "force" (wall_force / contact_force vs time),
/// "pressure_normalized" (P_N vs t_N with Wilbeck's theory at 10 % porosity for the case's
/// velocity, read from `reference_csv`), "reactions" (reaction_*), "energy" (energy_*). A plot
/// whose columns are absent is left out.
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
