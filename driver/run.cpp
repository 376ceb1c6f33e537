#include "driver/run.hpp"

#include "driver/run_common.hpp"
#include "io/case/case_file.hpp"

#include <fmt/core.h>
#include <omp.h>

namespace si::driver {

RunResult run_any(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs) {
  if (c.target.kind == TargetKind::rigid_plate) return run_case(c, out_dir, obs);
  return run_coupled_case(c, out_dir, obs);
}

namespace {

/// The newest checkpoint of `dir` that reads as sound (its header and checksum).
std::filesystem::path usable_checkpoint(const std::filesystem::path& dir, RunObserver& obs) {
  const auto newest = dir / kCheckpointFile;
  auto prev = newest;
  prev += ".prev";
  try {
    io::CheckpointReader check(newest);
    return newest;
  } catch (const io::CheckpointError& e) {
    if (!std::filesystem::exists(prev)) throw;
    io::CheckpointReader check(prev); // throws when that one is unusable too
    obs.on_log(LogLevel::warning, std::string(e.what()) + "; restarting from " + prev.string());
    return prev;
  }
}

} // namespace

RunResult restart_run(const std::filesystem::path& run_dir, RunObserver& obs, int threads) {
  Case c = io::load_case((run_dir / "case.toml").string());
  if (threads > 0) c.run.threads = threads;
  const auto file = usable_checkpoint(run_dir, obs);
  if (c.run.threads > 0) omp_set_num_threads(c.run.threads);
  const int nthreads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
  std::unique_ptr<Run> run =
      c.target.kind == TargetKind::rigid_plate ? make_rigid_plate_run(c) : make_coupled_run(c, obs);
  omp_set_num_threads(nthreads); // Gmsh may have changed it
  const Resume resume = read_checkpoint(file, checkpoint_case_text(c), *run);
  obs.on_log(LogLevel::info, fmt::format("restarted from {} at cycle {}, t = {:.6e} s",
                                         file.string(), run->cycle(), run->history_time()));
  return run_with_outputs(*run, c, run_dir, obs, true, &resume);
}

} // namespace si::driver
