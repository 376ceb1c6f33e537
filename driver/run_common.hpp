#pragma once
// What every file-writing driver loop (rigid plate, coupled) shares: the run folder with the case
// in it, and the finish that writes histories.csv and summary.json also when the solver breaks
// down, so that a failed run stays readable (DESIGN: robustness).
#include "core/case.hpp"
#include "core/error.hpp"
#include "core/run.hpp"
#include "driver/run_case.hpp"
#include "io/case_file.hpp"
#include "io/file_util.hpp"
#include "io/history_io.hpp"
#include "io/results_writer.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/core.h>
#include <initializer_list>
#include <memory>
#include <omp.h>
#include <string>
#include <system_error>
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

/// The summary entries both loops share: cycles, wall time, threads, throughput and the grid.
inline void set_run_stats(Summary& S, const RunResult& r, long long cycles, const GridSpec& g) {
  S.set("cycles", cycles);
  S.set("run_time_s", r.wall_s);
  S.set("threads", static_cast<long long>(omp_get_max_threads()));
  S.set("throughput.cell_cycles_per_s", r.cell_cycles_per_s);
  S.set("grid.cells", fmt::format("{} x {} x {}", g.cells[0], g.cells[1], g.cells[2]));
  S.set("grid.cell_size_m", g.spacing[0]);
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

/// Runs `run.loop(on_frame)` and, when `write_files`, writes each frame (if the case asks for
/// frames) and the histories at each output, then histories.csv and summary.json at the end.
/// A SolverError writes them with status "failed" and the error, is logged, and is rethrown.
/// `Runner` has: loop(on_frame), frame(), cycle(), hist, start (steady_clock) and
/// fill_summary(RunResult&, status).
template <class Runner>
RunResult run_with_outputs(Runner& run, const Case& c, const std::filesystem::path& out_dir,
                           RunObserver& obs, bool write_files) {
  std::unique_ptr<io::ResultWriter> writer;
  if (write_files && c.output.frames) writer = std::make_unique<io::ResultWriter>(out_dir);
  const auto write_histories = [&] {
    if (write_files) io::write_history_csv(out_dir / "histories.csv", run.hist);
  };
  const auto write_summary = [&](const RunResult& r) {
    write_histories();
    if (write_files) io::write_summary_json(out_dir / "summary.json", r.summary);
  };
  RunResult r;
  try {
    r = run.loop([&] {
      auto fr = run.frame();
      if (writer) writer->write_frame(*fr);
      write_histories();
      obs.on_frame(std::move(fr));
    });
  } catch (const SolverError& e) {
    RunResult fail;
    fail.out_dir = out_dir;
    fail.cycles = run.cycle();
    fail.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
    run.fill_summary(fail, "failed");
    fail.summary.set("error", std::string(e.what()));
    write_summary(fail);
    obs.on_log(LogLevel::error, e.what());
    throw;
  }
  r.out_dir = out_dir;
  run.fill_summary(r, run_status(r));
  write_summary(r);
  r.history = std::move(run.hist);
  return r;
}

} // namespace si::driver
