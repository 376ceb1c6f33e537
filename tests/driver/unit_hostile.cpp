// Legal but extreme cases (issue 13, "hostile but valid physics") on the tiny coupled plate: each
// either finishes with finite histories or stops with a SolverError that says why; none ends in
// NaN or hangs. The expected outcome of each is asserted, so a change of behaviour shows.
#include "core/error.hpp"
#include "driver/run.hpp"
#include "support_tiny_case.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <string>

namespace si::driver {
namespace {

struct Outcome {
  bool completed = false;
  std::string error;  ///< the SolverError, when it stopped
  bool finite = true; ///< every history value of a completed run
  long long cycles = 0;
  double wall_s = 0;
};

Outcome run_extreme(const std::function<void(Case&)>& change) {
  Case c = test::tiny_plate_case();
  c.run.end_time_s = 0.3e-3;
  c.run.output_interval_s = 0.1e-3;
  change(c);
  RunObserver obs;
  CoupledRunOptions o;
  o.write_files = false;
  Outcome out;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const RunResult r = run_coupled_case(c, {}, obs, o);
    out.completed = r.completed;
    out.cycles = r.cycles;
    for (const auto& col : r.history.columns())
      for (double v : col.values) out.finite = out.finite && std::isfinite(v);
  } catch (const SolverError& e) {
    out.error = e.what();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void print(const char* what, const Outcome& o) {
  std::printf("%s: %s, %lld cycles, %.1f s%s%s\n", what, o.completed ? "completed" : "stopped",
              o.cycles, o.wall_s, o.error.empty() ? "" : ": ", o.error.c_str());
}

TEST(Hostile, ThousandMetresPerSecondFinishes) {
  const Outcome o = run_extreme([](Case& c) { c.projectile.velocity_m_s = 1000; });
  print("1000 m/s", o);
  EXPECT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(o.finite);
}

TEST(Hostile, OneMicrometreShellsFinish) {
  const Outcome o = run_extreme([](Case& c) { c.target.thickness_m = 1e-6; });
  print("1 um shells", o);
  EXPECT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(o.finite);
}

TEST(Hostile, OneElementPerSideFinishes) {
  const Outcome o = run_extreme([](Case& c) { c.target.elements_per_side = 1; });
  print("1 element per side", o);
  EXPECT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(o.finite);
}

TEST(Hostile, DensityOfABillionFinishes) {
  const Outcome o = run_extreme([](Case& c) { c.projectile.density_kg_m3 = 1e9; });
  print("density 1e9", o);
  EXPECT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(o.finite);
}

TEST(Hostile, SafetyFactorOneFinishes) {
  const Outcome o = run_extreme([](Case& c) { c.run.dt_safety = 1.0; });
  print("dt_safety 1", o);
  EXPECT_TRUE(o.completed) << o.error;
  EXPECT_TRUE(o.finite);
}

} // namespace
} // namespace si::driver
