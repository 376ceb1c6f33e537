// softimpact line RUN_DIR --from X,Y,Z --to X,Y,Z --field NAME: an Euler grid field along a
// straight line at one frame (ParaView's Plot Over Line), as CSV (and a PNG plot).
#include "commands.hpp"
#include "core/error.hpp"
#include "io/results/field_line.hpp"
#include "io/results/results_reader.hpp"
#include "output_util.hpp"

#include <array>
#include <filesystem>
#include <fmt/core.h>

namespace si::cli {

namespace fs = std::filesystem;

namespace {
std::array<double, 3> parse_point(const std::string& s, const char* key) {
  std::array<double, 3> p{};
  char tail = 0;
  if (std::sscanf(s.c_str(), "%lf,%lf,%lf%c", &p[0], &p[1], &p[2], &tail) != 3)
    throw InputError("", 0, key, "expected X,Y,Z in metres, got '" + s + "'");
  return p;
}
} // namespace

void add_line_command(CLI::App& app) {
  struct Options {
    std::string run_dir, from, to, field, output, png, size = "1000x650";
    int samples = 200, component = -1, frame = -1;
    double time = -1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("line", "an Euler grid field along a line at one frame (plot "
                                         "over line), as CSV (and PNG)");
  cmd->add_option("RUN_DIR", opt->run_dir, "result folder of a run (holds results.pvd)")
      ->required();
  cmd->add_option("--from", opt->from, "start point X,Y,Z in m")->required();
  cmd->add_option("--to", opt->to, "end point X,Y,Z in m")->required();
  cmd->add_option("--field", opt->field,
                  "grid cell field (pressure, density, vf_<material>) or "
                  "node field (velocity)")
      ->required();
  cmd->add_option("--component", opt->component, "vector component (default: magnitude)");
  cmd->add_option("--samples", opt->samples, "points on the line, ends included")
      ->capture_default_str();
  auto* fr = cmd->add_option("--frame", opt->frame, "frame index (default: the last)");
  cmd->add_option("--time", opt->time, "time in s; the nearest frame")->excludes(fr);
  cmd->add_option("-o,--output", opt->output, "CSV file: arc, x, y, z [m], value, valid")
      ->required();
  cmd->add_option("--png", opt->png, "also plot the profile into this PNG");
  cmd->add_option("--size", opt->size, "PNG size WxH")->capture_default_str();
  cmd->callback([opt] {
    const auto p0 = parse_point(opt->from, "--from"), p1 = parse_point(opt->to, "--to");
    const auto size = parse_image_size(opt->size);
    const io::ResultReader reader{fs::path(opt->run_dir)};
    const std::size_t n = reader.frames().size();
    if (n == 0)
      throw InputError((fs::path(opt->run_dir) / "results.pvd").string(), 0, "frames",
                       "the run has no frames (case output.frames = false?)");
    std::size_t index = n - 1;
    if (opt->time >= 0) index = reader.nearest(opt->time);
    if (opt->frame >= 0) {
      if (static_cast<std::size_t>(opt->frame) >= n)
        throw InputError(
            "", 0, "--frame",
            fmt::format("frame {} is out of range: the run has {} (0..{})", opt->frame, n, n - 1));
      index = static_cast<std::size_t>(opt->frame);
    }
    const Frame f = reader.load(index);
    const std::string source = fmt::format("{} frame {}", opt->run_dir, index);
    if (!f.grid) throw InputError(source, 0, "--field", "this frame has no Euler grid");
    const io::LineProfile prof =
        io::sample_line(*f.grid, p0, p1, opt->samples, opt->field, opt->component, source);
    write_csv_file(opt->output, prof.to_history());
    if (opt->png.empty()) return;
    render::Series s;
    s.label = fmt::format("t = {:.4g} ms", f.time * 1e3);
    s.colour = render::series_colour(0);
    for (std::size_t i = 0; i < prof.arc_m.size(); ++i)
      if (prof.valid[i]) s.x.push_back(prof.arc_m[i]), s.y.push_back(prof.value[i]);
    render::PlotSpec spec;
    spec.title = fmt::format("{}: {} along ({:.3g}, {:.3g}, {:.3g}) -> ({:.3g}, {:.3g}, {:.3g}) m",
                             io::read_run_info(reader.directory()).case_name, prof.column, p0[0],
                             p0[1], p0[2], p1[0], p1[1], p1[2]);
    spec.x_label = "distance along the line";
    spec.x_unit = "m";
    spec.y_label = prof.column;
    spec.y_unit = prof.unit;
    spec.series.push_back(std::move(s));
    write_plot_png(spec, opt->png, size);
  });
}

} // namespace si::cli
