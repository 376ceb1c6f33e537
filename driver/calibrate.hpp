#pragma once
// The gelatin EOS calibration behind `softimpact calibrate` (docs/validation.md, "Calibration"):
// Wilbeck's rigid-plate test at several velocities, ONE constant set fitted so that the centre
// pressure's peak and plateau match the targets, by Nelder-Mead over (c0, k) of a linear
// Hugoniot or the polynomial's (C1, C2, C3).
#include "core/case.hpp"
#include "core/history.hpp"
#include "driver/run.hpp"

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace si::driver {

struct CalibrationTarget {
  double v = 0, peak = 0, plateau = 0; ///< velocity (m/s), peak and plateau P_N
};

/// The rows of a wilbeck-theory.csv style table with this porosity: peak P_N from its P_N_peak
/// column, the plateau given. InputError (file, line) for a malformed table or no such row.
std::vector<CalibrationTarget> read_calibration_targets(const std::filesystem::path& csv,
                                                        double porosity, double plateau);

/// Minimises `f` from `x0` (initial simplex: each coordinate x 1.06) until `max_evals`
/// evaluations (the last iteration may pass it); returns the best point and its value.
std::pair<std::vector<double>, double>
nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
            int max_evals);

struct CalibrationOptions {
  Case base;                              ///< mesh, projectile; its EOS is the start
  std::vector<CalibrationTarget> targets; ///< one run per target velocity per evaluation
  bool free_c = false;                    ///< fit C1, C2, C3 instead of (c0, k)
  int max_evals = 24;
  double end_tn = 0.8; ///< each run ends at t_N = end_tn
  /// Called after each evaluation: its number, the parameters, the objective.
  std::function<void(int, const std::vector<double>&, double)> on_eval;
};

struct CalibrationResult {
  std::vector<double> x;                  ///< (c0 m/s, k) or (C1, C2, C3) GPa
  std::array<double, 7> c{};              ///< polynomial EOS C0..C6, Pa
  double objective = 0;                   ///< sum of squared relative errors of peak and plateau
  std::vector<RigidPlateMetrics> metrics; ///< per target, at the best point
  std::vector<History> histories;         ///< per target, at the best point
};

CalibrationResult calibrate_eos(const CalibrationOptions& opt);

/// The fit as a Markdown table (simulated against target, per velocity).
std::string calibration_table(const std::vector<CalibrationTarget>& targets,
                              const std::vector<RigidPlateMetrics>& metrics);

} // namespace si::driver
