// softimpact render RUN_DIR: damage or displacement fringes on the deformed target with the
// gelatin's 0.5 volume-fraction surface, off-screen to PNG; starts a private Xvfb with no DISPLAY.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/results/results_reader.hpp"
#include "output_util.hpp"
#include "render/renderer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/core.h>
#include <optional>
#include <string>
#include <utility>

namespace si::cli {

namespace fs = std::filesystem;

namespace {

std::string default_field(const Frame& f) {
  if (!f.shell) return "";
  for (const auto& a : f.shell->cell_fields)
    if (a.name == "damage_mean") return a.name;
  return f.shell->cell_fields.empty() ? "" : f.shell->cell_fields.front().name;
}

std::optional<std::pair<double, double>> parse_range(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const auto colon = text.find(':', 1); // from 1: a MIN of "-1e-3" has no colon of its own
  auto number = [&](const std::string& part, double& v) {
    if (part.empty()) return false;
    std::size_t used = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      return false;
    }
    return used == part.size() && std::isfinite(v);
  };
  double lo = 0, hi = 0;
  if (colon == std::string::npos || !number(text.substr(0, colon), lo) ||
      !number(text.substr(colon + 1), hi))
    throw InputError("", 0, "--range", "expected MIN:MAX (two numbers), got '" + text + "'");
  if (!(lo < hi))
    throw InputError("", 0, "--range", fmt::format("MIN must be below MAX, got {:g}:{:g}", lo, hi));
  return std::pair{lo, hi};
}

struct RenderOptions {
  std::string run_dir, field, view = "iso", size = "1600x1200", output, sequence, range;
  double deform_scale = 1.0;
  int frame = -1;
  double time = -1;
  int component = -1;
  bool no_gelatin = false, show_eroded = false, no_mirror = false;
};

/// The frames to draw: all (--sequence), the nearest to --time, --frame, or the last.
std::vector<std::size_t> selected_frames(const io::ResultReader& reader, const RenderOptions& o) {
  const std::size_t n = reader.frames().size();
  std::vector<std::size_t> which;
  if (!o.sequence.empty()) {
    for (std::size_t i = 0; i < n; ++i) which.push_back(i);
  } else if (o.time >= 0) {
    which.push_back(reader.nearest(o.time));
  } else if (o.frame >= 0) {
    if (static_cast<std::size_t>(o.frame) >= n)
      throw InputError(
          "", 0, "--frame",
          fmt::format("{} is out of range: the run has {} frames (0..{})", o.frame, n, n - 1));
    which.push_back(static_cast<std::size_t>(o.frame));
  } else {
    which.push_back(n - 1);
  }
  return which;
}

} // namespace

void add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  auto* cmd = app.add_subcommand("render", "PNG of a result frame: fringe on the deformed target, "
                                           "gelatin surface, colour bar; no display needed");
  cmd->add_option("RUN_DIR", opt->run_dir, "result folder of a run (holds results.pvd)")
      ->required();
  auto* f = cmd->add_option("--frame", opt->frame, "frame index (default: the last)");
  cmd->add_option("--time", opt->time, "time in s; the nearest frame is drawn")->excludes(f);
  auto* field_opt =
      cmd->add_option("--field", opt->field,
                      "shell cell or point field (default damage_mean); '' for a plain surface");
  cmd->add_option("--component", opt->component, "vector component (default: magnitude)");
  cmd->add_option("--view", opt->view, "iso | front | back | section")
      ->check(CLI::IsMember({"iso", "front", "back", "section"}))
      ->capture_default_str();
  cmd->add_option("--size", opt->size, "image size WxH")->capture_default_str();
  auto* o = cmd->add_option("-o,--output", opt->output,
                            "PNG file (default RUN_DIR/images/<field>_<view>_NNNN.png)");
  cmd->add_option("--sequence", opt->sequence, "render every frame into this folder")->excludes(o);
  cmd->add_option("--range", opt->range,
                  "fixed colour range MIN:MAX (default: 0:1 for damage, else the frame's range)");
  cmd->add_option("--deform-scale", opt->deform_scale,
                  "draw the shell at X0 + S * displacement (1 as computed, 0 undeformed)")
      ->capture_default_str();
  cmd->add_flag("--no-gelatin", opt->no_gelatin, "leave out the gelatin surface");
  cmd->add_flag("--show-eroded", opt->show_eroded, "draw eroded elements too");
  cmd->add_flag("--no-mirror", opt->no_mirror,
                "draw only the modelled part of a symmetric run (default: the whole target, "
                "mirrored)");
  cmd->callback([opt, field_opt] {
    const std::optional<std::pair<double, double>> range = parse_range(opt->range);
    if (!std::isfinite(opt->deform_scale) || opt->deform_scale < 0)
      throw InputError("", 0, "--deform-scale",
                       fmt::format("expected a finite S >= 0, got {}", opt->deform_scale));
    const fs::path run(opt->run_dir);
    const io::ResultReader reader(run);
    if (reader.frames().empty())
      throw InputError((run / "results.pvd").string(), 0, "", "results.pvd lists no frame");
    const auto [w, h] = parse_image_size(opt->size);
    const io::RunInfo info = io::read_run_info(run);

    const std::vector<std::size_t> which = selected_frames(reader, *opt);

    render::SceneOptions scene;
    scene.view = opt->view == "front"     ? render::View::front
                 : opt->view == "back"    ? render::View::back
                 : opt->view == "section" ? render::View::section
                                          : render::View::iso;
    scene.component = opt->component;
    scene.show_gelatin = !opt->no_gelatin;
    scene.hide_eroded = !opt->show_eroded;
    scene.range = range;
    scene.deform_scale = opt->deform_scale;
    if (!opt->no_mirror) // a symmetric run's frames hold the modelled part only
      scene.mirror = {info.symmetry == "half" || info.symmetry == "quarter",
                      info.symmetry == "quarter"};

    render::DisplayGuard display; // before any VTK window: VTK aborts without an X server
    render::OffscreenRenderer renderer(w, h);
    for (std::size_t i : which) {
      const Frame frame = reader.load(i);
      scene.field = field_opt->count() == 0 ? default_field(frame) : opt->field;
      scene.title = fmt::format("{}   t = {:.3f} ms", info.case_name, frame.time * 1e3);
      if (opt->deform_scale != 1.0)
        scene.title += fmt::format("   deformation x {:g}", opt->deform_scale);
      try {
        renderer.set_frame(frame, scene);
      } catch (const std::invalid_argument& e) {
        throw InputError("", 0, "--field", e.what());
      }
      fs::path file;
      if (!opt->sequence.empty())
        file = fs::path(opt->sequence) / fmt::format("frame_{:04d}.png", i);
      else if (!opt->output.empty())
        file = opt->output;
      else
        file = run / "images" /
               fmt::format("{}_{}_{:04d}.png", scene.field.empty() ? "surface" : scene.field,
                           opt->view, i);
      if (file.has_parent_path()) fs::create_directories(file.parent_path());
      renderer.render().save_png(file.string());
      fmt::print("{}\n", file.string());
    }
  });
}

} // namespace si::cli
