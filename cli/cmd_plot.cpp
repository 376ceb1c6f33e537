// softimpact plot RUN_DIR [-o DIR]: PNG plots of histories.csv (force, P_N vs t_N with Wilbeck's
// theory, boundary reactions, energy balance), rendered off-screen; works with no DISPLAY.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/history_io.hpp"
#include "io/results_reader.hpp"
#include "output_util.hpp"
#include "render/plots.hpp"

#include <filesystem>
#include <fmt/core.h>

namespace si::cli {

namespace fs = std::filesystem;

void add_plot_command(CLI::App& app) {
  struct Options {
    std::string run_dir, out_dir;
    std::string size = "1000x650";
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("plot", "PNG plots of a run's histories (force, P_N vs t_N, "
                                         "reactions, energy); no display needed");
  cmd->add_option("RUN_DIR", opt->run_dir, "result folder of a run")->required();
  cmd->add_option("-o,--output", opt->out_dir, "folder for the PNGs (default RUN_DIR/images)");
  cmd->add_option("--size", opt->size, "image size WxH")->capture_default_str();
  cmd->callback([opt] {
    const fs::path run(opt->run_dir);
    const fs::path csv = run / "histories.csv";
    if (!fs::is_regular_file(csv))
      throw InputError(csv.string(), 0, "", "no histories.csv: not a result folder");
    const auto [w, h] = parse_image_size(opt->size);
    const History hist = io::read_history_csv(csv);
    const auto plots = render::run_plots(hist, io::read_run_info(run));
    if (plots.empty())
      throw InputError(csv.string(), 0, "",
                       "no plottable columns (time with wall_force/contact_force, reaction_*, "
                       "energy_*, or t_N with P_N)");
    const fs::path out = opt->out_dir.empty() ? run / "images" : fs::path(opt->out_dir);
    fs::create_directories(out);
    render::DisplayGuard display;
    for (const auto& [stem, spec] : plots) {
      const fs::path file = out / (stem + ".png");
      render::render_plot(spec, w, h).save_png(file.string());
      fmt::print("{}\n", file.string());
    }
  });
}

} // namespace si::cli
