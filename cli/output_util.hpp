#pragma once
// What the result-reading sub-commands share: the --size option, and writing a CSV or a plot PNG
// (creating the folder, printing the path written).
#include "core/error.hpp"
#include "core/history.hpp"
#include "io/results/history_io.hpp"
#include "render/plots.hpp"

#include <cstdio>
#include <filesystem>
#include <fmt/core.h>
#include <string>
#include <utility>

namespace si::cli {

/// "WxH" with both at least 64 pixels; anything else is an InputError on --size.
inline std::pair<int, int> parse_image_size(const std::string& s) {
  int w = 0, h = 0;
  if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64)
    throw InputError("", 0, "--size", "expected WxH with both at least 64, got '" + s + "'");
  return {w, h};
}

inline void write_csv_file(const std::filesystem::path& csv, const History& h) {
  if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path());
  io::write_history_csv(csv, h);
  fmt::print("{}\n", csv.string());
}

/// Renders `spec` into `png` (its own X server when there is no DISPLAY).
inline void write_plot_png(const render::PlotSpec& spec, const std::filesystem::path& png,
                           std::pair<int, int> size) {
  if (png.has_parent_path()) std::filesystem::create_directories(png.parent_path());
  render::DisplayGuard display;
  render::render_plot(spec, size.first, size.second).save_png(png.string());
  fmt::print("{}\n", png.string());
}

} // namespace si::cli
