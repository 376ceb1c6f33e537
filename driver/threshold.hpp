#pragma once
// Penetration-threshold search: bisection over the impact velocity, each probe a full coupled
// run (run_coupled_case) in its own sub-folder v_<speed> of the search folder. threshold.json and
// threshold.csv are rewritten after every probe, so a killed search keeps what it has
// (docs/threshold.md).
#include "core/case.hpp"
#include "core/run.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace si::driver {

/// One probe's outcome (from the run's summary).
struct ThresholdProbe {
  double velocity_m_s = 0;
  bool penetrated = false;
  long long eroded_elements = 0;
  double mass_beyond_kg = 0;
  double mass_beyond_fraction = 0;
  double peak_force_N = 0;
  double mean_force_N = 0;
  double impulse_N_s = 0;
  double run_time_s = 0;
  std::string folder;    ///< relative to the search folder
  bool completed = true; ///< false: the run was cancelled or stopped early (not a verdict)
};

struct ThresholdResult {
  /// Final bracket: the fastest probe that did not penetrate and the slowest that did.
  double not_penetrated_m_s = 0;
  double penetrated_m_s = 0;
  double threshold_m_s = 0;           ///< midpoint of the bracket
  bool converged = false;             ///< bracket width <= tolerance
  bool cancelled = false;             ///< stopped by the observer (bracket so far)
  std::vector<ThresholdProbe> probes; ///< in the order run
};

/// Runs one probe at `velocity_m_s` in `folder` (created by the caller's convention: the probe
/// function creates it when it writes files). Injected by tests; find_threshold(Case...) uses a
/// full coupled run.
using ThresholdProbeFn =
    std::function<ThresholdProbe(double velocity_m_s, const std::filesystem::path& folder)>;

/// Sub-folder name of a probe: "v_" and the speed in m/s with three decimals ("v_154.000").
std::string probe_folder_name(double velocity_m_s);

/// Bisection with an injected probe. Checks v_lo first (must not penetrate), then v_hi (must
/// penetrate): InputError naming --from / --to otherwise (the files keep the probe). Then halves
/// [lo, hi] until hi - lo <= tolerance_m_s, keeping lo not penetrated and hi penetrated. Writes
/// out_dir/threshold.json and threshold.csv after every probe. InputError for v_lo >= v_hi,
/// non-positive velocities or tolerance < 0.01 m/s. The observer's cancel_requested() is polled
/// between probes; a probe that comes back not completed stops the search (cancelled, not
/// recorded). `case_name` goes into threshold.json.
ThresholdResult find_threshold(double v_lo, double v_hi, double tolerance_m_s,
                               const std::filesystem::path& out_dir, RunObserver& obs,
                               const ThresholdProbeFn& probe, const std::string& case_name = {});

/// Bisection where each probe is run_coupled_case(base with projectile.velocity_m_s = v) in
/// out_dir / probe_folder_name(v). A cancelled probe run stops the search (not counted).
ThresholdResult find_threshold(const Case& base, double v_lo, double v_hi, double tolerance_m_s,
                               const std::filesystem::path& out_dir, RunObserver& obs);

} // namespace si::driver
