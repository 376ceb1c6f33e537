// softimpact history RUN_DIR --element ID | --node ID --field NAME: the value of one shell element
// or node at every frame of results.pvd, as CSV (and a PNG plot); works with no DISPLAY.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/results/field_history.hpp"
#include "output_util.hpp"

#include <filesystem>
#include <fmt/core.h>

namespace si::cli {

namespace fs = std::filesystem;

void add_history_command(CLI::App& app) {
  struct Options {
    std::string run_dir, field, output, png, size = "1000x650";
    long long element = -1, node = -1;
    int component = -1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("history", "time history of one shell element or node across the "
                                            "frames of a run, as CSV (and PNG)");
  cmd->add_option("RUN_DIR", opt->run_dir, "result folder of a run (holds results.pvd)")
      ->required();
  auto* el = cmd->add_option("--element", opt->element, "element index (0-based, as picked)");
  auto* nd = cmd->add_option("--node", opt->node, "node index (0-based)")->excludes(el);
  cmd->add_option("--field", opt->field, "cell field (element) or point field (node)")->required();
  cmd->add_option("--component", opt->component, "vector component (default: magnitude)");
  cmd->add_option("-o,--output", opt->output, "CSV file: time [s], value [unit]")->required();
  cmd->add_option("--png", opt->png, "also plot the history into this PNG");
  cmd->add_option("--size", opt->size, "PNG size WxH")->capture_default_str();
  cmd->callback([opt, el, nd] {
    if (el->count() == 0 && nd->count() == 0)
      throw InputError("", 0, "--element", "give --element ID or --node ID");
    const auto size = parse_image_size(opt->size);
    const io::ResultReader reader{fs::path(opt->run_dir)};
    const bool element = el->count() > 0;
    const io::FieldHistory hist =
        io::field_history(reader, element ? io::Entity::element : io::Entity::node,
                          element ? opt->element : opt->node, opt->field, opt->component);
    write_csv_file(opt->output, hist.to_history());
    if (opt->png.empty()) return;
    render::Series s;
    s.label = fmt::format("{} {}", element ? "element" : "node", hist.id);
    s.colour = render::series_colour(0);
    for (std::size_t i = 0; i < hist.time_s.size(); ++i) {
      s.x.push_back(hist.time_s[i]);
      s.y.push_back(hist.value[i]);
    }
    s.points = hist.time_s.size() == 1; // one frame: a marker, a line needs two points
    render::PlotSpec spec;
    spec.title = fmt::format("{}: {} of {} {}", io::read_run_info(reader.directory()).case_name,
                             hist.column, element ? "element" : "node", hist.id);
    spec.x_label = "time";
    spec.x_unit = "s";
    spec.y_label = hist.column;
    spec.y_unit = hist.unit;
    spec.series.push_back(std::move(s));
    write_plot_png(spec, opt->png, size);
  });
}

} // namespace si::cli
