// Resources estimated before any work, and bad input that writes nothing (issue 13): a case
// that cannot fit, or that breaks a grid limit, is refused before the run folder exists.
#include "core/error.hpp"
#include "driver/resources.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace fs = std::filesystem;

namespace si::driver {
namespace {

Case shipped(const char* name) {
  return io::load_case(fs::path(SI_RESOURCE_DIR) / "cases" / (std::string(name) + ".toml"));
}

struct Quiet : RunObserver {};

/// The key of the InputError `run_any` throws for `c`, and whether the folder stayed absent.
std::pair<std::string, bool> refuse(const Case& c, const std::string& tag) {
  const fs::path dir = fs::path(SI_BINARY_DIR) / "test_tmp" / ("rejected_" + tag);
  fs::remove_all(dir);
  Quiet obs;
  std::string key = "(no error)";
  try {
    (void)run_any(c, dir, obs);
  } catch (const InputError& e) {
    key = e.key();
  }
  return {key, !fs::exists(dir)};
}

TEST(Resources, RejectedCasesWriteNothing) {
  Case big = shipped("plate_154");
  big.target.elements_per_side = 100000; // 1e10 shells: refused by the estimate
  EXPECT_EQ(refuse(big, "big"), std::make_pair(std::string("target.elements_per_side"), true));
  Case coarse = shipped("plate_154");
  coarse.euler.cell_size_m = 0.5; // over the 0.05 m limit
  EXPECT_EQ(refuse(coarse, "cell"), std::make_pair(std::string("euler.cell_size_m"), true));
  Case tiny = shipped("wilbeck_117");
  tiny.euler.cell_size_m = 1e-5; // 7.7e12 cells: over the 4e8 limit
  EXPECT_EQ(refuse(tiny, "tiny"), std::make_pair(std::string("euler.cell_size_m"), true));
}

// The paper's plate, whole: 62 x 62 x 48 cells, 100 x 100 shells with 3 x 3 points each; the
// memory estimate is an upper bound of the measured 243 MB resident, within 1.5 x. The shipped
// case is a quarter: 31 x 31 x 48 cells, 2,500 shells.
TEST(Resources, EstimateCountsThePapersPlate) {
  Case c = shipped("plate_154");
  const ResourceEstimate q = estimate_resources(c);
  EXPECT_EQ(q.cells, 31u * 31u * 48u);
  EXPECT_EQ(q.shells, 2500u);
  EXPECT_EQ(q.coupling_points, 22500u);
  c.euler.symmetry = Symmetry::none;
  const ResourceEstimate e = estimate_resources(c);
  EXPECT_EQ(e.cells, 62u * 62u * 48u);
  EXPECT_EQ(e.shells, 10000u);
  EXPECT_EQ(e.coupling_points, 90000u);
  EXPECT_EQ(e.frames, 29u); // 1.4 ms every 0.05 ms, and frame 0
  EXPECT_GE(e.memory_bytes, 243e6);
  EXPECT_LE(e.memory_bytes, 1.5 * 243e6);
  c.output.frames = false;
  EXPECT_EQ(estimate_resources(c).disk_bytes, 0.0);
}

TEST(Resources, LimitsNameTheKeyToChange) {
  const Case w = shipped("wilbeck_117");
  const ResourceEstimate e = estimate_resources(w);
  try {
    check_resources(w, e, 1e8, 1e15);
    FAIL() << "100 MB accepted";
  } catch (const InputError& err) {
    EXPECT_EQ(err.key(), "euler.cell_size_m");
    EXPECT_NE(std::string(err.what()).find("GiB"), std::string::npos) << err.what();
  }
  try {
    check_resources(w, e, 1e15, 1e3);
    FAIL() << "1 kB of disk accepted";
  } catch (const InputError& err) {
    EXPECT_EQ(err.key(), "run.output_interval_s");
  }
  EXPECT_NO_THROW(check_resources(w, e, 1e15, 1e15));
}

// The cycle estimate against measured runs (session 6, 1 thread): plate_154 1,940 cycles to
// 1.4 ms (shell step 0.72 us), plate_154_coarse 389, wilbeck_117 670 (its Euler step shrinks
// under the impact's pressure, so the start's step overestimates it).
TEST(Resources, CycleEstimateFollowsTheStableStepOfTheRun) {
  const ResourceEstimate p = estimate_resources(shipped("plate_154"));
  EXPECT_NEAR(p.cycles, 1940, 0.05 * 1940);
  EXPECT_NEAR(p.dt_shell_s, 0.72e-6, 0.03e-6);
  EXPECT_NEAR(estimate_resources(shipped("plate_154_coarse")).cycles, 389, 0.05 * 389);
  const ResourceEstimate w = estimate_resources(shipped("wilbeck_117"));
  EXPECT_EQ(w.dt_shell_s, 0.0);
  EXPECT_GT(w.cycles, 670 / 1.6);
  EXPECT_LT(w.cycles, 670 * 1.1);
  EXPECT_GT(p.seconds_1thread, 0.5 * 51.4); // measured 51.4 s
  EXPECT_LT(p.seconds_1thread, 2.0 * 51.4);
  // Under the momentum rule a coupled run is estimated to its latest end, 6 l / V0.
  Case m = shipped("plate_154");
  m.run.end_rule = EndRule::momentum;
  EXPECT_NEAR(estimate_resources(m).cycles, std::ceil(6 * 0.127 / 154 / p.dt_shell_s), 1);
}

// A gelatin sound speed out of scale (density 1e-9 kg/m^3: c0 = 1.5e9 m/s) made each coupled
// cycle take about 1e6 Euler sub-steps, and the run never ended (found by the mutant-run test).
// It is refused up front, naming the density, and so is a rigid-plate run of 1e9 cycles.
TEST(Resources, AnEulerStepOutOfScaleIsRefusedBeforeAnyWork) {
  Case ring = shipped("halfring_side_130_coarse");
  ring.projectile.density_kg_m3 = 1e-9;
  const ResourceEstimate e = estimate_resources(ring);
  EXPECT_GT(e.dt_shell_s / e.dt_euler_s, 1e5);
  // Asserted directly first: without the check run_any would not return.
  ASSERT_THROW(check_resources(ring, e, 1e15, 1e15), InputError);
  EXPECT_EQ(refuse(ring, "sound_speed"),
            std::make_pair(std::string("projectile.density_kg_m3"), true));
  Case w = shipped("wilbeck_117_coarse");
  w.projectile.density_kg_m3 = 1e-9;
  EXPECT_GT(estimate_resources(w).cycles, kMaxCycles);
  ASSERT_THROW(check_resources(w, estimate_resources(w), 1e15, 1e15), InputError);
  EXPECT_EQ(refuse(w, "cycles"), std::make_pair(std::string("projectile.density_kg_m3"), true));
  Case long_run = shipped("wilbeck_117_coarse");
  long_run.run.end_time_s = 1e3;
  EXPECT_EQ(refuse(long_run, "end_time"), std::make_pair(std::string("run.end_time_s"), true));
  // A projectile of 1e-30 m (a mutant) made Gmsh throw from its own threads and end the process.
  Case flat = shipped("plate_154_coarse");
  flat.projectile.length_m = 1e-30;
  EXPECT_EQ(refuse(flat, "length"), std::make_pair(std::string("projectile.length_m"), true));
  Case thin = shipped("wilbeck_117_coarse");
  thin.projectile.diameter_m = 0.5 * thin.euler.cell_size_m;
  EXPECT_EQ(refuse(thin, "diameter"), std::make_pair(std::string("projectile.diameter_m"), true));
  // Every shipped case is far inside both limits.
  for (const char* name : {"plate_154", "halfring_center_134", "plate_springs_154", "wilbeck_250"})
    EXPECT_NO_THROW(check_resources(shipped(name), estimate_resources(shipped(name)), 1e15, 1e15))
        << name;
}

} // namespace
} // namespace si::driver
