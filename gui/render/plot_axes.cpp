#include "render/plot_axes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/core.h>
#include <utility>

namespace si::render {

UnitScale si_prefix(double max_abs, const std::string& unit) {
  int top = 0, bottom = 0; // allowed powers of 1000
  if (unit == "N" || unit == "Pa" || unit == "J" || unit == "W") {
    top = 3;
    bottom = -3;
  } else if (unit == "s" || unit == "m") {
    bottom = -3;
  } else {
    // No prefix: very small or large values get a power of ten in the unit instead ("1e-15 %").
    if (!(max_abs > 0) || !std::isfinite(max_abs) || (max_abs >= 1e-2 && max_abs < 1e4))
      return {1.0, unit};
    const int e = 3 * static_cast<int>(std::floor(std::log10(max_abs) / 3.0 + 1e-12));
    const std::string rest = unit.empty() || unit == "1" ? "" : " " + unit;
    return {std::pow(10.0, -e), fmt::format("1e{}", e) + rest};
  }
  if (!(max_abs > 0) || !std::isfinite(max_abs)) return {1.0, unit};
  const int p =
      std::clamp(static_cast<int>(std::floor(std::log10(max_abs) / 3.0 + 1e-12)), bottom, top);
  static constexpr std::array<const char*, 7> prefixes{"n", "\u00b5", "m", "", "k", "M", "G"};
  return {std::pow(10.0, -3.0 * p), std::string(prefixes[static_cast<std::size_t>(p + 3)]) + unit};
}

double nice_step(double raw) {
  const double e = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= raw * (1 - 1e-9)) return m * e;
  return 10.0 * e;
}

NiceAxis nice_axis(double lo, double hi, const std::string& unit, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0;
  if (lo > hi) std::swap(lo, hi);
  NiceAxis a;
  a.scale = si_prefix(std::max(std::abs(lo), std::abs(hi)), unit);
  double slo = lo * a.scale.factor, shi = hi * a.scale.factor;
  if (!(shi - slo > 1e-12 * std::max(std::abs(slo), std::abs(shi)))) { // flat: widen it
    const double half = 0.1 * std::abs(slo);
    if (half == 0) shi = 1; // all zero: 0..1
    slo -= half;
    shi += half;
  }
  a.step = nice_step((shi - slo) / std::max(1, max_ticks - 1));
  const auto k0 = static_cast<long long>(std::floor(slo / a.step + 1e-9));
  const auto k1 = static_cast<long long>(std::ceil(shi / a.step - 1e-9));
  for (long long k = k0; k <= k1; ++k) a.ticks.push_back(static_cast<double>(k) * a.step);
  if (a.ticks.size() < 2) a.ticks.push_back(a.ticks.back() + a.step);
  // The view ends at the outer tick when the data come within half a step of it, else just past
  // the data (2 % of the span): -0.03 .. 2.17 ms shows -0.07 .. 2.21, ticks 0 .. 2.
  const double pad = 0.02 * (shi - slo);
  a.view_lo = slo - a.ticks.front() <= 0.5 * a.step ? a.ticks.front() : slo - pad;
  a.view_hi = a.ticks.back() - shi <= 0.5 * a.step ? a.ticks.back() : shi + pad;
  std::vector<double> inside;
  for (double v : a.ticks)
    if (v >= a.view_lo - 1e-9 * a.step && v <= a.view_hi + 1e-9 * a.step) inside.push_back(v);
  if (inside.size() >= 2) {
    a.ticks = std::move(inside);
  } else { // a range within one step: the covering ticks
    a.view_lo = a.ticks.front();
    a.view_hi = a.ticks.back();
  }
  a.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(a.step) + 1e-9)));
  return a;
}

std::string NiceAxis::label(double v) const {
  if (std::abs(v) < 0.5 * step * 1e-6) v = 0; // no "-0"
  return fmt::format("{:.{}f}", v, decimals);
}

std::string axis_title(const std::string& quantity, const std::string& unit) {
  if (unit.empty() || unit == "1") return quantity;
  return quantity + " [" + unit + "]";
}

EnergyChart energy_chart(const std::string& c) {
  if (c.rfind("energy_", 0) != 0) return EnergyChart::none;
  auto has = [&](const char* s) { return c.find(s) != std::string::npos; };
  if (has("error")) return EnergyChart::error;
  if (has("total")) return EnergyChart::total;
  if (has("spring") || has("damping")) return EnergyChart::springs;
  if (has("coupling")) return EnergyChart::coupling;
  if (has("hourglass")) return EnergyChart::hourglass;
  if (has("eroded") || has("damage")) return EnergyChart::damage;
  if (has("remap") || has("boundary") || has("debris")) return EnergyChart::boundary;
  if (has("kinetic")) return EnergyChart::kinetic;
  if (has("internal") || has("viscous")) return EnergyChart::internal;
  return EnergyChart::boundary; // an unknown energy term still shows, with the transfers
}

namespace {
struct EnergyChartName {
  const char* key;
  const char* title;
};
constexpr std::array<EnergyChartName, kEnergyCharts> kEnergyNames{{
    {"kinetic", "Kinetic energy"},
    {"internal", "Internal energy"},
    {"damage", "Damage (eroded elements)"},
    {"hourglass", "Hourglass energy"},
    {"coupling", "Coupling energy"},
    {"springs", "Springs and damping"},
    {"boundary", "Boundary and remap transfers"},
    {"total", "Total energy"},
    {"error", "Energy balance error"},
}};
} // namespace

const char* energy_chart_title(EnergyChart c) {
  return c == EnergyChart::none ? "" : kEnergyNames[static_cast<std::size_t>(c)].title;
}

const char* energy_chart_key(EnergyChart c) {
  return c == EnergyChart::none ? "" : kEnergyNames[static_cast<std::size_t>(c)].key;
}

std::string energy_series_name(const std::string& column) {
  if (column == "energy_error_rel") return "(E - E0) / E0";
  std::string s = column.rfind("energy_", 0) == 0 ? column.substr(7) : column;
  const EnergyChart c = energy_chart(column);
  // energy_shell_kinetic in "Kinetic energy": "shell"; energy_kinetic: "kinetic".
  for (const char* word : {"_kinetic", "_internal", "_hourglass"})
    if (s.size() > std::char_traits<char>::length(word) && s.ends_with(word) &&
        (c == EnergyChart::kinetic || c == EnergyChart::internal || c == EnergyChart::hourglass))
      s.resize(s.size() - std::char_traits<char>::length(word));
  for (char& ch : s)
    if (ch == '_') ch = ' ';
  return s;
}

} // namespace si::render
