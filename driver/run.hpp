#pragma once
// Runs a case (docs/time-loop.md): Case -> Model (model.hpp) -> the one time loop (loop.hpp) over
// the rigid-plate Euler run or the coupled Euler + shell run -> histories, frames and the
// summary (observables.hpp, summary.hpp) in the run folder (case.toml, histories.csv,
// summary.json, results.pvd + frames). run_any is the one dispatch of `softimpact run` and the
// desktop app.
#include "core/case.hpp"
#include "core/history.hpp"
#include "core/run.hpp"
#include "driver/model.hpp"
#include "driver/observables.hpp"
#include "driver/summary.hpp"

#include <filesystem>
#include <string>

namespace si::driver {

/// A run's energy error (summary energy.error_rel) beyond this is a run that went unstable: the
/// 223 runs of the validation studies stay below 3.6e-4, the two broken ones were at 4.4 and 34.
inline constexpr double kEnergyErrorWarning = 0.01;

/// The warning a finished run gives for its energy error; empty when within kEnergyErrorWarning.
std::string energy_error_warning(double energy_error_rel);
/// The warning for a coupled run whose shell internal energy went below -1 % of the initial
/// total energy (internal energy is stored plus dissipated work: never negative), else "".
/// Catches a runaway that conserves the energy sum (a shell node fed by energy its element
/// created). Reads the history columns energy_shell_internal, energy_total and time.
std::string negative_energy_warning(const History& h);

struct RunResult {
  std::filesystem::path out_dir;
  bool completed = false; ///< reached the end time (or the end rule)
  bool cancelled = false;
  long long cycles = 0;
  int retries = 0; ///< cycles refused and taken again with half the step (loop.hpp)
  double end_time_s = 0;
  double wall_s = 0;
  double cell_cycles_per_s = 0; ///< active + inactive grid cells x cycles / wall second
  History history;
  RunSummary summary;
};

/// Any case: a rigid plate runs run_case, a plate or half-ring run_coupled_case.
RunResult run_any(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs);

/// A rigid-plate run without files (calibration, tests). Throws SolverError on breakdown.
RunResult simulate(const Case& c, RunObserver& obs, const SimulateOptions& opt = {});

/// A rigid-plate run writing `out_dir` (created). On a SolverError the histories and a summary
/// with status "failed" are written first, then the error is rethrown.
RunResult run_case(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs);

/// A plate or half_ring case. InputError for other target kinds. On a SolverError the
/// histories and a summary with status "failed" are written, then the error is rethrown.
RunResult run_coupled_case(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs,
                           const CoupledRunOptions& opt = {});

/// Continues the run in `run_dir` from its newest checkpoint (checkpoint.bin, or .prev when the
/// newest is damaged), with the folder's case.toml; `threads` > 0 overrides [run] threads.
/// The histories, frames and summary end as the uninterrupted run's would (docs/results.md,
/// "Checkpoints"). io::CheckpointError when no usable checkpoint is there.
RunResult restart_run(const std::filesystem::path& run_dir, RunObserver& obs, int threads = 0);

} // namespace si::driver
