#pragma once
// Readable plot axes, shared by Studio's Qt charts and `softimpact plot`'s VTK charts (no VTK, no
// Qt): an SI prefix chosen from the data (N -> kN, Pa -> MPa, s -> ms, m -> mm), round ticks in
// 1-2-5 steps, and the energy-balance charts a history's energy_* columns are sorted into.
#include <string>
#include <vector>

namespace si::render {

/// A unit with its prefix: value_shown = value_SI * factor, e.g. {1e-3, "kN"}.
struct UnitScale {
  double factor = 1.0;
  std::string unit; ///< "kN", "MPa", "ms", "mm"; the unit itself when it takes no prefix
};

/// The prefix that puts `max_abs` (in `unit`) in [1, 1000): N, Pa, J and W up to G, down to n;
/// s and m from their base down (no ks, no km). Other units ("1", "%", "m/s", "kg") keep no
/// prefix, but below 0.01 or from 1e4 take a power of ten: 2e-15 % -> {1e15, "1e-15 %"}.
UnitScale si_prefix(double max_abs, const std::string& unit);

/// The smallest 1, 2 or 5 times a power of ten that is >= raw (raw > 0).
double nice_step(double raw);

/// Axis of data in [lo, hi] (SI unit `unit`): scale, the view range and the round ticks in it
/// (shown unit), and the decimals their labels need. The view ends at the round tick beyond the
/// data when the data come within half a step of it (0 .. 351976 N: 0 .. 400 kN), else just past
/// the data (-25440 N: -33 kN, ticks from 0).
struct NiceAxis {
  UnitScale scale;
  double step = 1.0;
  std::vector<double> ticks; ///< shown unit, ascending, multiples of step within the view
  int decimals = 0;
  double view_lo = 0, view_hi = 1;
  double lo() const { return view_lo; }
  double hi() const { return view_hi; }
  std::string label(double shown_value) const; ///< "150", "0.5", "-100"
};
NiceAxis nice_axis(double lo, double hi, const std::string& unit, int max_ticks = 6);

/// "force [kN]"; just the quantity when the unit is empty or "1".
std::string axis_title(const std::string& quantity, const std::string& unit);

/// The energy balance, one chart each; `none` for a column that is not an energy_* column.
enum class EnergyChart {
  kinetic,
  internal,
  damage,
  hourglass,
  coupling,
  springs,
  boundary,
  total,
  error,
  none
};
inline constexpr int kEnergyCharts = static_cast<int>(EnergyChart::none);
EnergyChart energy_chart(const std::string& column);
/// "Kinetic energy", ..., "Energy balance error".
const char* energy_chart_title(EnergyChart c);
/// File stem / object-name part: "kinetic", "internal", ..., "error".
const char* energy_chart_key(EnergyChart c);
/// Legend name of an energy column in its chart: energy_shell_kinetic -> "shell",
/// energy_kinetic -> "kinetic", energy_error_rel -> "(E - E0) / E0".
std::string energy_series_name(const std::string& column);

} // namespace si::render
