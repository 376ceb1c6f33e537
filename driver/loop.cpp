#include "driver/loop.hpp"

#include "core/error.hpp"
#include "driver/progress.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <limits>

namespace si::driver {

namespace {

/// One cycle of at most `limit`; throws SolverError when it fails or leaves an unsound state.
void checked_step(Stepper& s, double limit) {
  s.step(limit);
  if (std::string bad = s.check(); !bad.empty()) throw SolverError(bad);
}

/// Takes one cycle; a failed one is taken again, from the state before it, with half its step.
/// `since`: the limits of the cycles since the last snapshot (the replay). Returns the limit used.
double take_cycle(Stepper& s, double limit, const std::vector<double>& since, RunObserver& obs,
                  LoopOutcome& out) {
  const double t0 = s.time(), dt0 = std::min(limit, s.next_dt());
  const long long cycle = s.cycle();
  try {
    checked_step(s, limit);
    return limit;
  } catch (const SolverError& first) {
    s.restore();
    for (double l : since) s.step(l); // bitwise back to the state before the failed cycle
    const double half = 0.5 * dt0;
    obs.on_log(LogLevel::warning,
               fmt::format("cycle {} at t = {:.6e} s refused ({}); taken again with half its step, "
                           "{:.3e} s",
                           cycle + 1, t0, first.what(), half));
    try {
      checked_step(s, half);
    } catch (const SolverError& again) {
      throw SolverError(fmt::format("{}; taken again with half the step ({:.3e} s) it failed "
                                    "too: {}",
                                    first.what(), half, again.what()));
    }
    ++out.retries;
    return half;
  }
}

} // namespace

LoopOutcome run_time_loop(Stepper& s, const LoopPlan& plan, RunObserver& obs,
                          const LoopHooks& hooks) {
  LoopOutcome out;
  const double t_end = plan.t_end_s;
  const double out_dt = plan.out_dt_s > 0 ? plan.out_dt_s : t_end;
  double next_out = plan.next_out_s;
  if (!plan.resume) {
    hooks.frame();
    next_out += out_dt;
  }
  ProgressThrottle progress(plan.start);
  auto last_checkpoint = plan.start;
  long long checkpoint_cycle = -1; // one checkpoint a cycle at most
  const auto checkpoint = [&] {
    if (!hooks.checkpoint || checkpoint_cycle == s.cycle()) return;
    hooks.checkpoint(next_out);
    checkpoint_cycle = s.cycle();
    last_checkpoint = std::chrono::steady_clock::now();
  };
  std::vector<double> since; // limits of the cycles taken since the snapshot
  bool saved = false;
  while (s.time() < t_end * (1 - 1e-12)) {
    if (obs.cancel_requested()) {
      if (obs.checkpoint_requested()) checkpoint(); // a signal: keep the state to restart from
      out.cancelled = true;
      break;
    }
    if (plan.max_cycles > 0 && s.cycle() >= plan.max_cycles) break;
    if (!saved || static_cast<int>(since.size()) >= std::max(1, plan.snapshot_every)) {
      s.save();
      since.clear();
      saved = true;
    }
    // A clipping stepper lands on the output and end times; the coupled one cannot (its shell
    // step comes from the last cycle), so its outputs fall on the next cycle.
    const double limit =
        s.clips() ? std::min(t_end, next_out) - s.time() : std::numeric_limits<double>::infinity();
    since.push_back(take_cycle(s, limit, since, obs, out));
    hooks.record();
    const bool ended = hooks.end_now && hooks.end_now();
    if (ended || s.time() >= next_out * (1 - 1e-12)) {
      hooks.frame(); // the last state is always a frame when the end rule ends the run
      while (next_out <= s.time() * (1 + 1e-12)) next_out += out_dt;
    }
    if (ended) {
      out.ended_by_rule = true;
      break;
    }
    progress.maybe_report(obs, s.time() - plan.t_shift_s, t_end - plan.t_shift_s, s.cycle(),
                          s.last_dt());
    const bool due =
        plan.checkpoint_every_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >=
            plan.checkpoint_every_s;
    if (due || obs.checkpoint_requested()) checkpoint();
  }
  out.completed = !out.cancelled && (out.ended_by_rule || s.time() >= t_end * (1 - 1e-12));
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - plan.start).count();
  return out;
}

} // namespace si::driver
