#pragma once
// What both kinds of run (rigid plate, coupled) share around the one time loop: the Run interface
// the loop and the writers see, the run folder with the case in it, and the finish that writes
// histories.csv and summary.json also when the solver breaks down, so that a failed run stays
// readable (DESIGN: robustness). Internal to the driver.
#include "core/case.hpp"
#include "core/error.hpp"
#include "core/run.hpp"
#include "driver/checkpoint.hpp"
#include "driver/loop.hpp"
#include "driver/resources.hpp"
#include "driver/run.hpp"
#include "driver/summary.hpp"
#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "io/results/checkpoint.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_writer.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/core.h>
#include <functional>
#include <initializer_list>
#include <memory>
#include <omp.h>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace si::driver {

/// Creates `out_dir` and writes the case there as case.toml (what was run, next to its results).
inline void prepare_run_dir(const Case& c, const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (!std::filesystem::is_directory(out_dir))
    throw io::FileError("cannot create run folder " + out_dir.string() + ": " + ec.message());
  io::write_file_atomic(out_dir / "case.toml", io::case_to_toml(c));
}

/// The summary entries both kinds of run share: cycles, wall time, threads, throughput, grid.
inline void set_run_stats(RunSummary& S, const RunResult& r, long long cycles, const GridSpec& g) {
  S.cycles = cycles;
  S.run_time_s = r.wall_s;
  S.threads = static_cast<long long>(omp_get_max_threads());
  S.throughput_cell_cycles_per_s = r.cell_cycles_per_s;
  S.grid_cells = fmt::format("{} x {} x {}", g.cells[0], g.cells[1], g.cells[2]);
  S.grid_cell_size_m = g.spacing[0];
}

/// One history value: its column's name and unit, beside the value.
struct HistoryValue {
  const char* name;
  const char* unit;
  double value;
};

/// Appends a row; the first row (on an empty history) makes the columns, in its order.
inline void append_row(History& h, std::initializer_list<HistoryValue> row) {
  if (h.columns().empty())
    for (const auto& c : row) h.add_column(c.name, c.unit);
  std::vector<double> v;
  v.reserve(row.size());
  for (const auto& c : row) v.push_back(c.value);
  h.append(v);
}

/// The summary's status of a run that ended without a SolverError.
inline std::string run_status(const RunResult& r) {
  return r.completed ? "completed" : (r.cancelled ? "cancelled" : "stopped");
}

/// A run as the time loop and the writers see it: a Stepper with its histories, frames, end
/// rule and summary (the rigid-plate and the coupled runs).
class Run : public Stepper {
public:
  History hist;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  virtual LoopPlan plan() const = 0;
  /// Appends the history row of the current state.
  virtual void record() = 0;
  virtual std::shared_ptr<Frame> frame() const = 0;
  /// The run's own end rule, after record() (the coupled momentum rule).
  virtual bool end_now() { return false; }
  /// Time as the histories show it (the solver's - t_shift).
  virtual double history_time() const { return time(); }
  virtual double grid_cells() const = 0;
  /// Fills r.summary for the final state; `status`: completed|cancelled|stopped|failed.
  virtual void fill_summary(RunResult& r, const std::string& status) = 0;
  /// Files the run writes next to summary.json (name, text), from the state fill_summary saw.
  virtual std::vector<std::pair<std::string, std::string>> extra_files() const { return {}; }
  /// The run's own state in a checkpoint: the solvers' snapshots and the run's accumulators
  /// (driver/checkpoint.cpp writes the loop's, the histories' and the frames' around it).
  virtual void write_state(io::CheckpointWriter& w) = 0;
  virtual void read_state(io::CheckpointReader& r) = 0;
  double wall_before_s = 0; ///< wall time of the run before its restart
};

/// The two kinds of run (rigid_run.cpp, coupled_run.cpp).
std::unique_ptr<Run> make_rigid_plate_run(const Case& c);
std::unique_ptr<Run> make_coupled_run(const Case& c, RunObserver& obs,
                                      const CoupledRunOptions& opt = {});

/// The case as a checkpoint names it: case_to_toml without what a restart may change (threads,
/// checkpoint interval) and without the file it was read from.
inline std::string checkpoint_case_text(Case c) {
  c.source_file.clear();
  c.run.threads = 0;
  c.run.checkpoint_interval_s = 0;
  return io::case_to_toml(c);
}

/// What run_loop adds to the run's own plan: checkpoints and a restart.
struct LoopExtras {
  std::function<void(double next_out_s)> checkpoint;
  double checkpoint_every_s = 0;
  const Resume* resume = nullptr;
};

/// Runs the loop of `run`, `on_frame` at each output, and returns the outcome as a RunResult
/// (no summary yet).
inline RunResult run_loop(Run& run, RunObserver& obs, const std::function<void()>& on_frame,
                          const LoopExtras& extras = {}) {
  LoopPlan plan = run.plan();
  run.start = plan.start = std::chrono::steady_clock::now();
  plan.checkpoint_every_s = extras.checkpoint_every_s;
  if (extras.resume) plan.resume = true, plan.next_out_s = extras.resume->next_out_s;
  const LoopOutcome o = run_time_loop(
      run, plan, obs,
      {[&] { run.record(); }, on_frame, [&] { return run.end_now(); }, extras.checkpoint});
  RunResult r;
  r.completed = o.completed;
  r.cancelled = o.cancelled;
  r.retries = o.retries;
  r.cycles = run.cycle();
  r.end_time_s = run.history_time();
  r.wall_s = o.wall_s + run.wall_before_s;
  r.cell_cycles_per_s =
      r.wall_s > 0 ? run.grid_cells() * static_cast<double>(r.cycles) / r.wall_s : 0;
  return r;
}

/// Runs `run` and, when `write_files`, writes each frame (if the case asks for frames) and the
/// histories at each output, then histories.csv and summary.json at the end. A SolverError
/// writes them with status "failed" and the error, is logged, and is rethrown.
inline RunResult run_with_outputs(Run& run, const Case& c, const std::filesystem::path& out_dir,
                                  RunObserver& obs, bool write_files,
                                  const Resume* resume = nullptr) {
  std::unique_ptr<io::ResultWriter> writer;
  if (write_files && c.output.frames) {
    io::ResultWriterOptions wo;
    wo.clean = !resume; // a restart keeps the frames written before its checkpoint
    writer = std::make_unique<io::ResultWriter>(out_dir, wo);
  }
  if (writer && resume) writer->resume(resume->entries, resume->frames);
  LoopExtras extras;
  extras.resume = resume;
  if (write_files) {
    extras.checkpoint_every_s = c.run.checkpoint_interval_s;
    extras.checkpoint = [&, text = checkpoint_case_text(c)](double next_out) {
      const auto file = out_dir / kCheckpointFile;
      const double wall =
          run.wall_before_s +
          std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
      write_checkpoint(file, text, run, next_out, wall, writer.get());
      obs.on_log(LogLevel::info, fmt::format("checkpoint at cycle {}, t = {:.6e} s: {}",
                                             run.cycle(), run.history_time(), file.string()));
    };
  }
  const auto write_histories = [&] {
    if (write_files) io::write_history_csv(out_dir / "histories.csv", run.hist);
  };
  const auto write_summary = [&](const RunResult& r) {
    write_histories();
    if (!write_files) return;
    for (const auto& [name, text] : run.extra_files()) io::write_file_atomic(out_dir / name, text);
    io::write_summary_json(out_dir / "summary.json", summary_entries(r.summary));
  };
  RunResult r;
  try {
    r = run_loop(
        run, obs,
        [&] {
          auto fr = run.frame();
          if (writer) writer->write_frame(*fr);
          write_histories();
          obs.on_frame(std::move(fr));
        },
        extras);
  } catch (const SolverError& e) {
    RunResult fail;
    fail.out_dir = out_dir;
    fail.cycles = run.cycle();
    fail.wall_s =
        run.wall_before_s +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
    run.fill_summary(fail, "failed");
    fail.summary.error = std::string(e.what());
    write_summary(fail);
    obs.on_log(LogLevel::error, e.what());
    throw;
  }
  r.out_dir = out_dir;
  run.fill_summary(r, run_status(r));
  write_summary(r);
  // A run whose energy balance broke (an instability a cycle's checks did not catch) still has
  // a verdict; say that it is not to be trusted.
  if (const std::string w = energy_error_warning(r.summary.energy_error_rel); !w.empty())
    obs.on_log(LogLevel::warning, w);
  if (const std::string w = negative_energy_warning(run.hist); !w.empty())
    obs.on_log(LogLevel::warning, w);
  r.history = std::move(run.hist);
  return r;
}

/// What both entry points do before a run: threads, and every check that can reject the case
/// before the folder is made (bad input writes nothing: the estimate first, then the model's own
/// checks while it is built by `make`, which may run Gmsh and so change the thread count).
template <class Make>
auto prepare_run(const Case& c, const std::filesystem::path& out_dir, Make&& make) {
  if (c.run.threads > 0) omp_set_num_threads(c.run.threads);
  check_resources(c, out_dir);
  const int threads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
  auto run = make();
  omp_set_num_threads(threads);
  return run;
}

} // namespace si::driver
