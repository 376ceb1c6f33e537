#include "render/colour_maps.hpp"

#include <algorithm>
#include <cmath>

namespace si::render {
namespace {

template <std::size_t N>
std::array<double, 3> interpolate(const std::array<std::array<double, 3>, N>& pts, double t) {
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(N - 1);
  const auto i = std::min(static_cast<std::size_t>(t), N - 2);
  const double f = t - static_cast<double>(i);
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = pts[i][k] + f * (pts[i + 1][k] - pts[i][k]);
  return c;
}

} // namespace

std::array<double, 3> sequential_colour(double t) {
  // viridis at 0, 1/8, ..., 1 (matplotlib's table): perceptually uniform and colour-blind safe.
  static constexpr std::array<std::array<double, 3>, 9> pts{{{0.267, 0.005, 0.329},
                                                             {0.283, 0.141, 0.458},
                                                             {0.230, 0.322, 0.546},
                                                             {0.173, 0.449, 0.558},
                                                             {0.128, 0.567, 0.551},
                                                             {0.158, 0.684, 0.502},
                                                             {0.369, 0.789, 0.383},
                                                             {0.678, 0.864, 0.190},
                                                             {0.993, 0.906, 0.144}}};
  return interpolate(pts, t);
}

std::array<double, 3> diverging_colour(double t) {
  // Moreland's cool-warm at 0, 1/4, ..., 1.
  static constexpr std::array<std::array<double, 3>, 5> pts{{{0.230, 0.299, 0.754},
                                                             {0.552, 0.690, 0.996},
                                                             {0.865, 0.865, 0.865},
                                                             {0.958, 0.604, 0.482},
                                                             {0.706, 0.016, 0.150}}};
  return interpolate(pts, t);
}

ColourMapKind colour_map_for(const std::string& field) {
  return field.starts_with("displacement") ? ColourMapKind::diverging : ColourMapKind::sequential;
}

} // namespace si::render
