// softimpact plot RUN_DIR [-o DIR] [--format png,svg,csv]: plots of histories.csv (force, P_N vs
// t_N with Wilbeck's theory, boundary reactions, the energy balance one chart per term) with SI
// prefixes and round ticks, rendered off-screen to PNG and SVG, and each chart's data as CSV;
// works with no DISPLAY.
// softimpact plot RUN_DIR RUN_DIR... : the runs' contact forces and reactions on common axes.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_reader.hpp"
#include "output_util.hpp"
#include "render/plots.hpp"

#include <filesystem>
#include <fmt/core.h>
#include <vector>

namespace si::cli {

namespace fs = std::filesystem;

void add_plot_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> run_dirs, labels;
    std::string out_dir;
    std::string size = "1000x650";
    std::vector<std::string> formats{"png"};
  };
  auto opt = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("plot", "plots of a run's histories (force, P_N vs t_N, reactions, "
                                 "energy balance) as PNG, SVG, CSV; no display needed");
  cmd->add_option("RUN_DIR", opt->run_dirs,
                  "result folder of a run; several: their forces and reactions compared")
      ->required();
  cmd->add_option("-o,--output", opt->out_dir,
                  "folder for the PNGs (default the first RUN_DIR's images)");
  cmd->add_option("--size", opt->size, "image size WxH")->capture_default_str();
  cmd->add_option("--format", opt->formats,
                  "what to write per chart, comma-separated: png, svg, csv (default png)")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg", "csv"}));
  cmd->add_option("--labels", opt->labels,
                  "curve labels of compared runs, one per RUN_DIR (default the folder names)")
      ->delimiter(',');
  cmd->callback([opt] {
    const auto [w, h] = parse_image_size(opt->size);
    if (!opt->labels.empty() && opt->labels.size() != opt->run_dirs.size())
      throw InputError(
          "", 0, "--labels",
          fmt::format("{} labels for {} runs", opt->labels.size(), opt->run_dirs.size()));
    std::vector<render::LabelledHistory> runs;
    for (std::size_t r = 0; r < opt->run_dirs.size(); ++r) {
      const std::string& dir = opt->run_dirs[r];
      const fs::path csv = fs::path(dir) / "histories.csv";
      if (!fs::is_regular_file(csv))
        throw InputError(csv.string(), 0, "", "no histories.csv: not a result folder");
      // Compared runs are labelled by folder: threshold probes share a case name.
      const std::string label = opt->labels.empty()
                                    ? fs::weakly_canonical(fs::path(dir)).filename().string()
                                    : opt->labels[r];
      runs.push_back({label, io::read_history_csv(csv)});
    }
    const fs::path first(opt->run_dirs.front());
    const auto plots = runs.size() == 1
                           ? render::run_plots(runs[0].history, io::read_run_info(first))
                           : render::compare_plots(runs);
    if (plots.empty())
      throw InputError((first / "histories.csv").string(), 0, "",
                       runs.size() == 1
                           ? "no plottable columns (time with wall_force/contact_force, "
                             "reaction_*, energy_*, or t_N with P_N)"
                           : "no run has time with contact_force/wall_force or reaction_*");
    const fs::path out = opt->out_dir.empty() ? first / "images" : fs::path(opt->out_dir);
    fs::create_directories(out);
    render::DisplayGuard display;
    for (const auto& [stem, spec] : plots)
      for (const std::string& format : opt->formats) {
        const fs::path file = out / (stem + "." + format);
        if (format == "png") render::render_plot(spec, w, h).save_png(file.string());
        if (format == "svg") render::write_plot_svg(spec, file, w, h);
        if (format == "csv") render::write_plot_csv(spec, file);
        fmt::print("{}\n", file.string());
      }
  });
}

} // namespace si::cli
