#pragma once
// How a running simulation talks to whoever runs it (CLI progress bar, GUI worker thread).
// The solver calls these from its own thread; implementations must be thread-safe where needed.
#include "core/frame.hpp"

#include <memory>
#include <string>

namespace si {

struct Progress {
  double time_s = 0, end_time_s = 0;
  long long cycle = 0;
  double dt_s = 0;
  double cycles_per_s = 0; ///< wall-clock rate
  double eta_s = 0;        ///< wall-clock estimate to the end
};

enum class LogLevel { info, warning, error };

class RunObserver {
public:
  virtual ~RunObserver() = default;
  virtual void on_progress(const Progress&) {}
  /// Called at each output time with an immutable snapshot (safe to keep and read elsewhere).
  virtual void on_frame(std::shared_ptr<const Frame>) {}
  virtual void on_log(LogLevel, const std::string&) {}
  /// Polled every cycle; true stops the run cleanly after the current cycle (results kept).
  virtual bool cancel_requested() { return false; }
  /// Polled every cycle; true writes a checkpoint after the current cycle (runs that write
  /// files). With cancel_requested() it is written before the run stops (SIGTERM / SIGINT).
  virtual bool checkpoint_requested() { return false; }
};

} // namespace si
