// softimpact run CASE.toml [-o DIR] [--threads N]: one simulation with a progress bar.
#include "commands.hpp"
#include "core/error.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/core.h>
#include <omp.h>
#include <string>

namespace si::cli {
namespace {

/// Set by SIGTERM / SIGINT: the run writes a checkpoint and stops (exit kExitStoppedBySignal).
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
}

class TerminalProgress : public RunObserver {
public:
  bool cancel_requested() override { return g_signal != 0; }
  bool checkpoint_requested() override { return g_signal != 0; }
  void on_progress(const Progress& p) override {
    const double f = p.end_time_s > 0 ? std::min(1.0, p.time_s / p.end_time_s) : 0.0;
    const int width = 30, fill = static_cast<int>(f * width + 0.5);
    std::string bar(static_cast<std::size_t>(fill), '#');
    bar.resize(width, '.');
    fmt::print(stderr,
               "\r[{}] {:5.1f} %  t = {:.4f} / {:.4f} ms  cycle {}  {:.0f} cycles/s  ETA {:.0f} s ",
               bar, 100 * f, p.time_s * 1e3, p.end_time_s * 1e3, p.cycle, p.cycles_per_s, p.eta_s);
    std::fflush(stderr);
    shown_ = true;
  }
  void on_log(LogLevel level, const std::string& msg) override {
    if (shown_) fmt::print(stderr, "\n");
    fmt::print(stderr, "{}: {}\n",
               level == LogLevel::error ? "error"
                                        : (level == LogLevel::warning ? "warning" : "info"),
               msg);
  }
  void finish() {
    if (shown_) fmt::print(stderr, "\n");
  }

private:
  bool shown_ = false;
};

void print_coupled_summary(const driver::RunResult& r, const std::filesystem::path& dir) {
  const driver::RunSummary& s = r.summary;
  fmt::print("{} at t = {:.4f} ms after {} cycles in {:.1f} s\n",
             r.completed ? "completed" : (r.cancelled ? "cancelled" : "stopped"),
             r.end_time_s * 1e3, r.cycles, r.wall_s);
  fmt::print("  penetrated: {} ({} eroded elements, {:.1f} % of the gelatin gone through; "
             "criterion: a hole and > {:.0f} %)\n",
             s.penetrated ? "yes" : "no", s.eroded_elements,
             100 * s.penetration_mass_through_fraction,
             100 * s.penetration_mass_fraction_threshold);
  fmt::print("  gelatin beyond the back face at the end {:.1f} %; leaked behind intact shells "
             "(more than two cells) at most {:.2f} %\n",
             100 * s.penetration_mass_beyond_fraction, 100 * s.penetration_leaked_fraction_max);
  fmt::print("  contact force: peak {:.1f} kN, mean {:.1f} kN; impulse {:.2f} N s = {:.3f} m V0\n",
             s.force_peak_N / 1e3, s.force_mean_N / 1e3, s.impulse_N_s, s.impulse_ratio_to_mV0);
  fmt::print("  energy error {:.2e}, mass error {:.1e}; results in {}\n", s.energy_error_rel,
             s.mass_error_rel, dir.string());
}

void print_rigid_plate_summary(const driver::RunResult& r, const std::filesystem::path& dir) {
  const driver::RunSummary& s = r.summary;
  fmt::print("{} at t = {:.4f} ms after {} cycles in {:.1f} s ({:.2f} M cell-cycles/s)\n",
             r.completed ? "completed" : (r.cancelled ? "cancelled" : "stopped"),
             r.end_time_s * 1e3, r.cycles, r.wall_s, r.cell_cycles_per_s / 1e6);
  fmt::print("  centre pressure: peak P_N = {:.2f} ({:.1f} MPa) at t_N = {:.3f}, plateau P_N "
             "= {:.3f}\n",
             s.peak_P_N, s.peak_pressure_Pa / 1e6, s.peak_t_N, s.plateau_P_N);
  fmt::print(
      "  impulse {:.2f} N s = {:.3f} m V0, load ends at t_N = {:.2f}, peak force {:.1f} kN\n",
      s.impulse_N_s, s.impulse_ratio_to_mV0, s.load_end_t_N, s.force_peak_N / 1e3);
  fmt::print("  z-momentum of m V0: plate {:.4f} + gelatin still moving {:.4f} + out of the grid "
             "{:.4f} + discarded {:.1e} (balance error {:.1e})\n",
             s.momentum_walls_ratio, s.momentum_gelatin_ratio, s.momentum_outflow_ratio,
             s.momentum_discarded_ratio + 0.0, // + 0.0: no "-0.0"
             s.momentum_balance_rel.value_or(0.0));
  fmt::print("  energy error {:.2e}, mass error {:.1e}; results in {}\n", s.energy_error_rel,
             s.mass_error_rel, dir.string());
}

/// Prints the run's summary; after a SIGTERM / SIGINT stop, the exit says so.
void finish_run(const driver::RunResult& r, const std::filesystem::path& dir, bool coupled) {
  if (coupled)
    print_coupled_summary(r, dir);
  else
    print_rigid_plate_summary(r, dir);
  if (g_signal != 0)
    throw StoppedBySignal(fmt::format(
        "stopped by signal {} after a checkpoint; continue with: softimpact run --restart {}",
        static_cast<int>(g_signal), dir.string()));
}

} // namespace

void add_run_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("run", "run a case (rigid plate: Euler only; plate, half_ring: coupled)");
  static std::string case_file, out_dir;
  static int threads = 0;
  static double checkpoint_min = 0;
  static std::string restart_dir;
  auto* case_opt = cmd->add_option("case", case_file, "case file (TOML)");
  cmd->add_option("-o,--output", out_dir,
                  "run folder (default: [output] directory or runs/<case>)");
  cmd->add_option("--threads", threads, "OpenMP threads (default: [run] threads or all)");
  cmd->add_option("--checkpoint-every-min", checkpoint_min,
                  "write a checkpoint every M minutes of wall time (default: [run] "
                  "checkpoint_interval_s)")
      ->check(CLI::NonNegativeNumber);
  auto* restart_opt = cmd->add_option(
      "--restart", restart_dir,
      "continue the run in this folder from its newest checkpoint (its own case.toml)");
  restart_opt->excludes(case_opt);
  cmd->callback([] {
    std::signal(SIGTERM, on_stop_signal);
    std::signal(SIGINT, on_stop_signal);
    TerminalProgress obs;
    if (!restart_dir.empty()) {
      fmt::print("restarting {} from its checkpoint\n", restart_dir);
      driver::RunResult r;
      try {
        r = driver::restart_run(restart_dir, obs, threads);
      } catch (...) {
        obs.finish();
        throw;
      }
      obs.finish();
      finish_run(r, restart_dir, r.summary.target != "rigid_plate");
      return;
    }
    if (case_file.empty()) throw InputError("", 0, "case", "give a case file or --restart DIR");
    Case c = io::load_case(case_file);
    if (threads > 0) c.run.threads = threads;
    if (checkpoint_min > 0) c.run.checkpoint_interval_s = 60 * checkpoint_min;
    if (c.run.threads > 0) omp_set_num_threads(c.run.threads);
    const std::filesystem::path dir =
        !out_dir.empty() ? std::filesystem::path(out_dir)
                         : (!c.output.directory.empty() ? std::filesystem::path(c.output.directory)
                                                        : std::filesystem::path("runs") / c.name);
    const bool coupled = c.target.kind != TargetKind::rigid_plate;
    if (coupled) {
      fmt::print("case {}: {} m/s onto a {} (coupled Euler + shell), {} thread(s) -> {}\n", c.name,
                 c.projectile.velocity_m_s, io::to_string(c.target.kind), omp_get_max_threads(),
                 dir.string());
    } else {
      const auto model = driver::make_rigid_plate_model(c);
      fmt::print(
          "case {}: {} m/s, Euler grid {} x {} x {} cells of {:.1f} mm, {} thread(s) -> {}\n",
          c.name, c.projectile.velocity_m_s, model.grid.cells[0], model.grid.cells[1],
          model.grid.cells[2], model.grid.spacing[0] * 1e3, omp_get_max_threads(), dir.string());
    }
    driver::RunResult r;
    try {
      r = driver::run_any(c, dir, obs); // the only dispatch, as Studio's
    } catch (...) {
      obs.finish();
      throw;
    }
    obs.finish();
    finish_run(r, dir, coupled);
  });
}

} // namespace si::cli
