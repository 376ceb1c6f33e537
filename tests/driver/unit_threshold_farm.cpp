// The probe farm: `--jobs 2` runs two `softimpact run` child processes at once, and each
// probe's histories.csv is byte for byte the one of that velocity run alone in this process.
#include "core/error.hpp"
#include "driver/run.hpp"
#include "driver/threshold.hpp"
#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "support_tiny_case.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace si::driver {
namespace {

namespace fs = std::filesystem;

Case tiny_case() {
  Case c = test::tiny_plate_case();
  c.name = "farm";
  c.run.end_time_s = 3e-4; // the fixed rule: short runs (bitwise identity is rule-independent)
  c.run.output_interval_s = 1e-4;
  return c;
}

TEST(ThresholdFarm, ConcurrentProbesAreBitwiseIdenticalToSingleRuns) {
  const fs::path dir = fs::path(SI_BINARY_DIR) / "threshold_unit" / "farm";
  fs::remove_all(dir);
  const Case base = tiny_case();
  RunObserver obs;
  ThresholdOptions o;
  o.jobs = 2;
  // 60 and 100 m/s run together (round 0); at 0.3 ms neither penetrates: a bad bracket, which is
  // reported after both probes are kept.
  EXPECT_THROW(find_threshold(base, 60, 100, 5, dir, obs, o, SI_CLI_EXE, true), InputError);
  const auto j = nlohmann::json::parse(io::read_file(dir / "threshold.json"));
  ASSERT_EQ(j["probes"].size(), 2u);
  EXPECT_EQ(j["status"], "bad_bracket");
  for (double v : {60.0, 100.0}) {
    SCOPED_TRACE(v);
    const fs::path probe = dir / probe_folder_name(v);
    ASSERT_TRUE(fs::exists(probe / "histories.csv")) << io::read_file(probe / "log.txt");
    const fs::path alone = dir / ("alone_" + probe_folder_name(v));
    run_coupled_case(probe_case(base, v, true), alone, obs);
    const std::string a = io::read_file(probe / "histories.csv");
    const std::string b = io::read_file(alone / "histories.csv");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "histories.csv differ";
  }
}

TEST(ThresholdFarm, AProbeStoppedAfterItsCheckpointGoesOnFromIt) {
  const fs::path dir = fs::path(SI_BINARY_DIR) / "threshold_unit" / "farm_restart";
  fs::remove_all(dir);
  const Case base = tiny_case();
  const Case c60 = probe_case(base, 60, true);
  // The 60 m/s probe was stopped (a SIGTERM, a time limit) after a checkpoint at cycle 30.
  struct Stop : RunObserver {
    int cycles = 0, polls = 0;
    bool checkpoint_requested() override { return ++cycles == 30; }
    bool cancel_requested() override { return ++polls > 40; }
  } stop;
  const fs::path p60 = dir / probe_folder_name(60);
  ASSERT_TRUE(run_coupled_case(c60, p60, stop).cancelled);
  RunObserver obs;
  ThresholdOptions o;
  o.jobs = 2;
  o.resume = true;
  EXPECT_THROW(find_threshold(base, 60, 100, 5, dir, obs, o, SI_CLI_EXE, true), InputError);
  const std::string log = io::read_file(p60 / "log.txt");
  EXPECT_NE(log.find("restarted from"), std::string::npos) << log;
  const fs::path alone = dir / "alone_60";
  run_coupled_case(c60, alone, obs);
  EXPECT_TRUE(io::read_file(p60 / "histories.csv") == io::read_file(alone / "histories.csv"));
}

} // namespace
} // namespace si::driver
