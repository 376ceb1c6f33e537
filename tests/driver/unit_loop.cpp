// The one time loop (driver/loop.hpp) on a stepper whose every cycle is on record: outputs, end
// rules, cancellation, and the refusal of a failed cycle (snapshot, bitwise replay, half step).
#include "core/error.hpp"
#include "driver/loop.hpp"
#include "driver/model.hpp"
#include "io/case/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace si::driver {
namespace {

/// Steps of `stable` (or less); its state is the list of the steps taken, so a replay that is
/// not exact shows. `fail_at`: the cycle (1-based) whose steps longer than `fail_above` throw
/// (or give a NaN with `nan`).
class Recorder : public Stepper {
public:
  double stable = 1e-3;
  long long fail_at = -1;
  double fail_above = 0;
  bool nan = false, clipping = true;
  std::vector<double> dts, saved;
  int saves = 0, restores = 0;

  double time() const override {
    double t = 0;
    for (double d : dts) t += d;
    return t;
  }
  long long cycle() const override { return static_cast<long long>(dts.size()); }
  double last_dt() const override { return dts.empty() ? 0 : dts.back(); }
  double next_dt() const override { return stable; }
  bool clips() const override { return clipping; }
  void step(double limit) override {
    const double dt = std::min(stable, limit);
    dts.push_back(nan && cycle() + 1 == fail_at && dt > fail_above
                      ? std::numeric_limits<double>::quiet_NaN()
                      : dt);
    if (!nan && cycle() == fail_at && dt > fail_above)
      throw SolverError("negative density in cell 7");
  }
  void save() override { saved = dts, ++saves; }
  void restore() override { dts = saved, ++restores; }
  std::string check() override {
    return std::isfinite(time()) ? std::string() : std::string("NaN in the energies");
  }
};

struct Counts {
  int records = 0, frames = 0;
  std::vector<double> frame_times;
};

LoopOutcome run(Stepper& s, LoopPlan plan, Counts& n, RunObserver& obs,
                std::function<bool()> end_now = {}) {
  return run_time_loop(s, plan, obs,
                       {[&] { ++n.records; },
                        [&] {
                          ++n.frames;
                          n.frame_times.push_back(s.time());
                        },
                        std::move(end_now),
                        {}});
}

TEST(TimeLoop, ClippingStepperLandsOnEveryOutputAndTheEnd) {
  Recorder s;
  s.stable = 0.3e-3;
  Counts n;
  RunObserver obs;
  const LoopOutcome o = run(s, {.t_end_s = 2e-3, .out_dt_s = 0.5e-3}, n, obs);
  EXPECT_TRUE(o.completed);
  EXPECT_EQ(o.retries, 0);
  ASSERT_EQ(n.frames, 5); // 0, 0.5, 1, 1.5, 2 ms
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(n.frame_times[k], 0.5e-3 * k, 1e-15);
  EXPECT_EQ(n.records, s.cycle());
  EXPECT_NEAR(s.time(), 2e-3, 1e-15);
}

TEST(TimeLoop, NonClippingStepperPutsTheOutputOnTheNextCycle) {
  Recorder s;
  s.stable = 0.3e-3;
  s.clipping = false;
  Counts n;
  RunObserver obs;
  run(s, {.t_end_s = 1e-3, .out_dt_s = 0.5e-3}, n, obs);
  // Cycles end at 0.3, 0.6, 0.9, 1.2 ms: frames at 0, 0.6 (first past 0.5) and 1.2 (past 1.0).
  ASSERT_EQ(n.frames, 3);
  EXPECT_NEAR(n.frame_times[1], 0.6e-3, 1e-15);
  EXPECT_NEAR(n.frame_times[2], 1.2e-3, 1e-15);
}

TEST(TimeLoop, EndRuleCancelAndMaxCyclesStopTheLoop) {
  RunObserver obs;
  {
    Recorder s;
    Counts n;
    const LoopOutcome o =
        run(s, {.t_end_s = 1.0, .out_dt_s = 0.1}, n, obs, [&] { return s.cycle() == 7; });
    EXPECT_TRUE(o.completed && o.ended_by_rule);
    EXPECT_EQ(s.cycle(), 7);
    EXPECT_EQ(n.frames, 2); // the start and the last state
  }
  {
    Recorder s;
    Counts n;
    const LoopOutcome o = run(s, {.t_end_s = 1.0, .max_cycles = 5}, n, obs);
    EXPECT_FALSE(o.completed);
    EXPECT_EQ(s.cycle(), 5);
  }
  struct Cancel : RunObserver {
    int polls = 0;
    bool cancel_requested() override { return ++polls > 3; }
  } cancel;
  Recorder s;
  Counts n;
  const LoopOutcome o = run(s, {.t_end_s = 1.0}, n, cancel);
  EXPECT_TRUE(o.cancelled);
  EXPECT_FALSE(o.completed);
  EXPECT_EQ(s.cycle(), 3);
}

/// The steps of an undisturbed run with cycle `k` (1-based) taken at half the step, but for the
/// last one (clipped onto the end time).
std::vector<double> expected_steps(double stable, int cycles, int k) {
  std::vector<double> v(static_cast<std::size_t>(cycles - 1), stable);
  v[static_cast<std::size_t>(k - 1)] = 0.5 * stable;
  return v;
}

TEST(TimeLoop, AFailedCycleIsReplayedFromTheSnapshotAndTakenWithHalfItsStep) {
  for (const bool nan : {false, true}) {
    Recorder s;
    s.fail_at = 21; // 5 cycles after the snapshot at cycle 16
    s.fail_above = 0.6e-3;
    s.nan = nan;
    Counts n;
    struct Log : RunObserver {
      std::string warning;
      void on_log(LogLevel l, const std::string& m) override {
        if (l == LogLevel::warning) warning = m;
      }
    } log;
    const LoopOutcome o = run(s, {.t_end_s = 30e-3, .snapshot_every = 16}, n, log);
    EXPECT_TRUE(o.completed);
    EXPECT_EQ(o.retries, 1);
    EXPECT_EQ(s.restores, 1);
    // The replay is exact: every cycle but the refused one has its full step, once.
    const int cycles = static_cast<int>(s.dts.size());
    EXPECT_EQ(std::vector<double>(s.dts.begin(), s.dts.end() - 1), expected_steps(1e-3, cycles, 21))
        << (nan ? "NaN" : "throw");
    EXPECT_NEAR(s.dts.back(), 0.5e-3, 1e-15); // clipped onto the end
    EXPECT_EQ(n.records, cycles);             // the refused attempt is not recorded
    EXPECT_NE(log.warning.find("cycle 21"), std::string::npos) << log.warning;
    EXPECT_NE(log.warning.find(nan ? "NaN" : "negative density"), std::string::npos);
  }
}

TEST(TimeLoop, ACycleThatFailsAgainAtHalfItsStepStopsTheRunWithBothDiagnoses) {
  Recorder s;
  s.fail_at = 4;
  s.fail_above = 0.1e-3; // the half step fails too
  Counts n;
  RunObserver obs;
  try {
    run(s, {.t_end_s = 30e-3}, n, obs);
    FAIL() << "no SolverError";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("negative density in cell 7"), std::string::npos) << m;
    EXPECT_NE(m.find("half the step"), std::string::npos) << m;
  }
  EXPECT_EQ(n.records, 3);
}

} // namespace
} // namespace si::driver

namespace si::driver {
namespace {

/// The Euler solver of the coarse 117 m/s Wilbeck case under the loop. `fail_at`: that cycle
/// (1-based), when taken with its full step, wrecks the state (a NaN velocity) and throws, as a
/// breakdown mid-cycle would. `halve_at`: that cycle is taken with half its step from the start
/// (the reference the retry must reproduce).
class EulerStepper : public Stepper {
public:
  explicit EulerStepper(const Case& c) {
    const RigidPlateModel m = make_rigid_plate_model(c);
    s = std::make_unique<euler::EulerSolver>(m.grid, m.materials, m.bc, euler_options(c, {}));
    Case placed = c;
    placed.projectile.standoff_m = m.standoff_m;
    place_projectile(*s, placed, m.grid, false);
  }
  std::unique_ptr<euler::EulerSolver> s;
  euler::EulerSnapshot snap;
  long long fail_at = -1, halve_at = -1;

  double time() const override { return s->time(); }
  long long cycle() const override { return s->cycle(); }
  double last_dt() const override { return s->last_dt(); }
  double next_dt() const override { return s->next_dt(); }
  void step(double limit) override {
    const double stable = s->next_dt();
    if (s->cycle() + 1 == halve_at) limit = 0.5 * std::min(limit, stable);
    s->step(limit);
    if (s->cycle() == fail_at && s->last_dt() > 0.75 * stable) {
      s->set_node_velocity(0, std::numeric_limits<double>::quiet_NaN(), 0, 0);
      throw SolverError("planted breakdown");
    }
  }
  void save() override { s->save_state(snap); }
  void restore() override { s->restore_state(snap); }
};

TEST(TimeLoop, ARefusedEulerCycleEndsBitwiseWhereAHalfStepFromTheStartEnds) {
  const Case c =
      io::load_case(std::string(SI_SOURCE_DIR) + "/resources/cases/wilbeck_117_coarse.toml");
  const LoopPlan plan{.t_end_s = 1.0, .max_cycles = 40, .snapshot_every = 16};
  RunObserver obs;
  Counts n1, n2;
  EulerStepper retried(c), reference(c);
  retried.fail_at = 21; // 5 cycles after the snapshot of cycle 16: replayed, then halved
  reference.halve_at = 21;
  const LoopOutcome o = run(retried, plan, n1, obs);
  const LoopOutcome r = run(reference, plan, n2, obs);
  EXPECT_EQ(o.retries, 1);
  EXPECT_EQ(r.retries, 0);
  ASSERT_EQ(retried.cycle(), 40);
  ASSERT_EQ(reference.cycle(), 40);
  EXPECT_EQ(retried.time(), reference.time());
  const auto a = retried.s->state().block(), b = reference.s->state().block();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(retried.s->totals().wall_impulse_N_s, reference.s->totals().wall_impulse_N_s);
  EXPECT_EQ(n1.records, 40); // the refused attempt and the replayed cycles are not recorded
}

} // namespace
} // namespace si::driver
