#pragma once
// The colour maps of si_render, as functions so tests can check rendered pixels against them.
#include <array>
#include <string>

namespace si::render {

enum class ColourMapKind { sequential, diverging };

/// Sequential map (viridis control points) for damage-like fields, t in [0, 1].
std::array<double, 3> sequential_colour(double t);
/// Diverging map (Moreland cool-warm) for signed fields such as displacement, t in [0, 1].
std::array<double, 3> diverging_colour(double t);
/// The map a field is drawn with: diverging for displacement*, sequential otherwise.
ColourMapKind colour_map_for(const std::string& field);

/// Gelatin surface colour (pink, absent from both maps so tests can find it).
inline constexpr std::array<double, 3> gelatin_colour{0.93, 0.45, 0.72};

} // namespace si::render
