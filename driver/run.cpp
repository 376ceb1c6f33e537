#include "driver/run.hpp"

#include "driver/run_common.hpp"
#include "io/case/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace si::driver {

RunResult run_any(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs) {
  if (c.target.kind == TargetKind::rigid_plate) return run_case(c, out_dir, obs);
  return run_coupled_case(c, out_dir, obs);
}

namespace {

/// A reader of the newest checkpoint of `dir` that is sound (its header and checksum: read once,
/// here); the previous one when the newest is damaged.
io::CheckpointReader usable_checkpoint(const std::filesystem::path& dir, RunObserver& obs) {
  const auto newest = dir / kCheckpointFile;
  auto prev = newest;
  prev += ".prev";
  try {
    return io::CheckpointReader(newest);
  } catch (const io::CheckpointError& e) {
    if (!std::filesystem::exists(prev)) throw;
    io::CheckpointReader r(prev); // throws when that one is unusable too
    obs.on_log(LogLevel::warning, std::string(e.what()) + "; restarting from " + prev.string());
    return r;
  }
}

} // namespace

std::string energy_error_warning(double energy_error_rel) {
  if (!(std::abs(energy_error_rel) > kEnergyErrorWarning) && std::isfinite(energy_error_rel))
    return {};
  return fmt::format("the energy error is {:.3g} (more than {:g} %): the run went unstable "
                     "somewhere (histories.csv, energy_error_rel); do not trust its verdict "
                     "and forces",
                     energy_error_rel, 100 * kEnergyErrorWarning);
}

std::string negative_energy_warning(const History& h) {
  const HistoryColumn *ie = h.find("energy_shell_internal"), *et = h.find("energy_total"),
                      *t = h.find("time");
  if (!ie || !et || !t || h.rows() == 0 || !(et->values[0] > 0)) return {};
  const auto low = std::min_element(ie->values.begin(), ie->values.end());
  const double e0 = et->values[0];
  if (!(*low < -kEnergyErrorWarning * e0)) return {};
  const std::size_t at = static_cast<std::size_t>(low - ie->values.begin());
  return fmt::format("the shell's internal energy fell to {:.4g} J at t = {:.4g} s ({:.3g} of the "
                     "initial energy): a shell instability (histories.csv, "
                     "energy_shell_internal); do not trust the forces after it",
                     *low, t->values[at], *low / e0);
}

RunResult restart_run(const std::filesystem::path& run_dir, RunObserver& obs, int threads) {
  Case c = io::load_case((run_dir / "case.toml").string());
  if (threads > 0) c.run.threads = threads;
  io::CheckpointReader reader = usable_checkpoint(run_dir, obs);
  auto run = prepare_run(c, run_dir, [&] {
    return c.target.kind == TargetKind::rigid_plate ? make_rigid_plate_run(c)
                                                    : make_coupled_run(c, obs);
  });
  const Resume resume = read_checkpoint(reader, checkpoint_case_text(c), *run);
  obs.on_log(LogLevel::info,
             fmt::format("restarted from {} at cycle {}, t = {:.6e} s", reader.file().string(),
                         run->cycle(), run->history_time()));
  return run_with_outputs(*run, c, run_dir, obs, true, &resume);
}

} // namespace si::driver
