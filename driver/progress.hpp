#pragma once
// Progress reports for the observer at most every `period` of wall time (the CLI bar and the GUI
// need a few per second, not one per cycle). Shared by every driver loop.
#include "core/run.hpp"

#include <chrono>

namespace si::driver {

class ProgressThrottle {
public:
  using Clock = std::chrono::steady_clock;
  explicit ProgressThrottle(Clock::time_point start,
                            std::chrono::milliseconds period = std::chrono::milliseconds(200))
      : start_(start), last_(start), period_(period) {}

  /// `time_s` and `end_time_s` as the user sees them; the ETA scales the wall time so far.
  void maybe_report(RunObserver& obs, double time_s, double end_time_s, long long cycle,
                    double dt_s) {
    const auto now = Clock::now();
    if (now - last_ <= period_) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    Progress p;
    p.time_s = time_s;
    p.end_time_s = end_time_s;
    p.cycle = cycle;
    p.dt_s = dt_s;
    p.cycles_per_s = wall > 0 ? cycle / wall : 0;
    p.eta_s = time_s > 0 ? wall * (end_time_s - time_s) / time_s : 0;
    obs.on_progress(p);
  }

private:
  Clock::time_point start_, last_;
  std::chrono::milliseconds period_;
};

} // namespace si::driver
