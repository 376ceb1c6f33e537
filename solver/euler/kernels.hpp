#pragma once
// Constants and small helpers the solver's phase files share (not part of the API).
namespace si::euler::detail {

constexpr double kPure = 1e-9; // fraction below which a material counts as absent in a cell

/// Van Leer limited slope of the differences a (upwind) and b (downwind).
inline double van_leer(double a, double b) {
  const double ab = a * b;
  return ab > 0.0 ? 2.0 * ab / (a + b) : 0.0;
}

} // namespace si::euler::detail
