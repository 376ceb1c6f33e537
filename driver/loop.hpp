#pragma once
// The one time loop of every run (rigid plate and coupled, docs/time-loop.md): it asks a Stepper
// for cycles, records after each, emits frames at the output times, polls cancellation, reports
// progress, and ends at the end time, at max_cycles or when the run's own end rule says so.
// A cycle that fails (a SolverError: negative density, a NaN, an inverted element...) is refused:
// the loop goes back to its last snapshot, replays the cycles since (bitwise the same), and takes
// the failed cycle again with half its step. Only when that fails too does the run stop, with
// both diagnoses.
#include "core/run.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace si::driver {

/// What the loop advances: one solver or a coupled pair.
class Stepper {
public:
  virtual ~Stepper() = default;
  virtual double time() const = 0; ///< simulated time, s
  virtual long long cycle() const = 0;
  virtual double last_dt() const = 0;
  /// The step the next cycle takes when nothing limits it (its stable step), s.
  virtual double next_dt() const = 0;
  /// One cycle of at most `dt_limit`. A stepper that cannot end on an arbitrary time (the
  /// coupled one: its shell step comes from the last cycle) honours limits below its own step
  /// only, and `clips()` says whether outputs land exactly.
  virtual void step(double dt_limit) = 0;
  virtual bool clips() const { return true; }
  /// Snapshot for the retry: everything a cycle changes, so that restore() + the same steps give
  /// bitwise the same state.
  virtual void save() = 0;
  virtual void restore() = 0;
  /// After a cycle: empty when the state is sound, else what is wrong (a NaN in the energies).
  virtual std::string check() { return {}; }
};

struct LoopPlan {
  double t_end_s = 0;       ///< solver time at which the run ends
  double out_dt_s = 0;      ///< interval between frames (<= 0: one at the start and the end)
  long long max_cycles = 0; ///< > 0: stop (not completed) after this many cycles
  double t_shift_s = 0;     ///< solver time - the histories' time (progress shows the latter)
  /// Cycles between snapshots (a retry replays at most this many). A snapshot copies the whole
  /// Euler state (98 MB on the paper plate); every 16 cycles that was 6 % of a 2-thread probe.
  int snapshot_every = 64;
  double checkpoint_every_s = 0; ///< > 0: hooks.checkpoint() after this much wall time
  /// A restarted run: no frame at the start, the next output at `next_out_s`.
  bool resume = false;
  double next_out_s = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(); ///< wall clock
};

struct LoopHooks {
  std::function<void()> record;  ///< after each accepted cycle
  std::function<void()> frame;   ///< at the start, at each output time and at an early end
  std::function<bool()> end_now; ///< after record(): the run's own end rule (may be empty)
  /// Writes a checkpoint of the state after the cycle just taken; its argument is the loop's
  /// next output time (may be empty: no checkpoints).
  std::function<void(double next_out_s)> checkpoint;
};

struct LoopOutcome {
  bool completed = false; ///< reached the end time or the end rule
  bool cancelled = false;
  bool ended_by_rule = false; ///< end_now() ended it
  int retries = 0;            ///< cycles refused and taken again with half the step
  double wall_s = 0;          ///< from plan.start to the end of the loop
};

/// Runs `s` from its current state to the plan's end. Throws SolverError when a refused cycle
/// fails again with half its step. Checkpoints: every plan.checkpoint_every_s of wall time, and
/// when the observer asks (checkpoint_requested(): a signal), also right before a cancel.
LoopOutcome run_time_loop(Stepper& s, const LoopPlan& plan, RunObserver& obs,
                          const LoopHooks& hooks);

} // namespace si::driver
