#pragma once
// The process farm: runs cases side by side as child processes
// `exe run <folder>/case.toml -o <folder> --threads T` (or `exe run --restart <folder>` when the
// folder holds a checkpoint of that very case), at most `jobs` at a time, each one's output in
// <folder>/log.txt and its outcome read back from <folder>/summary.json. The threshold search's
// probes and the parameter sweep's points run through it; each run is the same as running that
// case alone (bitwise: the child is a plain `softimpact run`).
#include "core/case.hpp"
#include "core/run.hpp"
#include "driver/threshold.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace si::driver {

struct FarmOptions {
  std::filesystem::path exe;  ///< the softimpact executable
  int jobs = 1;               ///< runs at once, >= 1
  int threads = 1;            ///< OpenMP threads of each run
  std::string what = "probe"; ///< how the log names a run ("threshold probe", "sweep point")
};

/// Runs cases[i] in folders[i] (created); calls done(i, outcome) as each finishes and returns
/// the outcomes in the order given. A run whose summary says "failed", or that leaves none, is a
/// SolverError after the running ones end; the observer's cancel_requested() sends SIGTERM to
/// the running children (their outcomes come back not completed).
std::vector<ThresholdProbe> run_farm(const std::vector<Case>& cases,
                                     const std::vector<std::filesystem::path>& folders,
                                     const FarmOptions& options, RunObserver& obs,
                                     const ThresholdProbeDone& done);

} // namespace si::driver
