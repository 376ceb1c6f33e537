// Checkpoint and restart (driver/checkpoint.hpp): a run stopped after a checkpoint and restarted
// ends with the histories, the last frame and the summary of the run that was never stopped,
// bitwise, for the tiny coupled plate (eroding) and the coarse Wilbeck case, on 1 and 2 threads;
// a damaged checkpoint, one of another version and one of another case are refused.
#include "driver/checkpoint.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "io/results/history_io.hpp"
#include "support_tiny_case.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace si::driver {
namespace {

/// Asks for one checkpoint at the end of cycle `at`, and stops the run `more` cycles later
/// (without one): a run killed after its checkpoint.
struct StopAfterCheckpoint : RunObserver {
  int at, more, cycles = 0, polls = 0;
  StopAfterCheckpoint(int a, int m) : at(a), more(m) {}
  bool checkpoint_requested() override { return ++cycles == at; }
  bool cancel_requested() override { return ++polls > at + more; }
};

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SI_BINARY_DIR) / "restart_tests" / name;
  fs::remove_all(d);
  return d;
}

std::string bytes(const fs::path& f) {
  return io::read_file(f);
}

/// summary.json without the wall-clock entries (and the thread count, which a restart may change).
std::string summary_without_timing(const fs::path& dir) {
  RunSummary s = summary_from_json(io::read_summary_json(dir / "summary.json"));
  s.run_time_s = s.throughput_cell_cycles_per_s = 0;
  s.threads = 0;
  return io::summary_to_json(summary_entries(s)).dump();
}

Case tiny_coupled(int threads) {
  Case c = test::tiny_plate_case();
  c.projectile.velocity_m_s = 300; // erodes: the checkpoint carries damage and eroded elements
  c.target.thickness_m = 0.0005;
  c.output.frames = true;
  c.run.end_time_s = 0.6e-3;
  c.run.output_interval_s = 0.1e-3;
  c.run.threads = threads;
  return c;
}

/// The frame files of a run folder, by name.
std::vector<std::string> frame_files(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.ends_with(".vtu") || n.ends_with(".vti")) v.push_back(n);
  }
  std::sort(v.begin(), v.end());
  return v;
}

void expect_same_run(const fs::path& a, const fs::path& b, const std::string& last_frame) {
  EXPECT_EQ(bytes(a / "histories.csv"), bytes(b / "histories.csv"));
  EXPECT_EQ(bytes(a / "results.pvd"), bytes(b / "results.pvd"));
  const auto fa = frame_files(a);
  ASSERT_EQ(fa, frame_files(b)); // the frames before the checkpoint are kept
  ASSERT_FALSE(fa.empty());
  EXPECT_EQ(fa.back(), last_frame);
  for (const auto& f : fa) EXPECT_EQ(bytes(a / f), bytes(b / f)) << f;
  EXPECT_EQ(summary_without_timing(a), summary_without_timing(b));
}

TEST(Restart, StoppedCoupledRunRestartedEndsBitwiseAsTheUninterruptedOne) {
  for (const int threads : {1, 2}) {
    const Case c = tiny_coupled(threads);
    RunObserver quiet;
    const fs::path ref = fresh_dir("coupled_ref_" + std::to_string(threads));
    const RunResult r0 = run_coupled_case(c, ref, quiet);
    ASSERT_TRUE(r0.completed);
    ASSERT_GT(r0.summary.eroded_elements, 0) << "the case must erode for the test to mean much";
    const fs::path dir = fresh_dir("coupled_" + std::to_string(threads));
    StopAfterCheckpoint stop(static_cast<int>(r0.cycles / 2), 7);
    const RunResult r1 = run_coupled_case(c, dir, stop);
    ASSERT_TRUE(r1.cancelled);
    ASSERT_TRUE(fs::exists(dir / kCheckpointFile));
    const RunResult r2 = restart_run(dir, quiet, 3 - threads); // the other thread count
    EXPECT_TRUE(r2.completed);
    EXPECT_EQ(r2.cycles, r0.cycles);
    expect_same_run(ref, dir, "shell_0006.vtu"); // frames at 0, 0.1, ..., 0.6 ms
  }
}

// Multi-rate ([run] multi_rate): a cycle is one Euler step with the shells sub-cycled inside it,
// so a checkpoint falls on an Euler step boundary; the restarted run ends bitwise as the
// uninterrupted one, and takes fewer cycles than single rate (the sub-cycling happened).
TEST(Restart, StoppedMultiRateRunRestartedEndsBitwiseAsTheUninterruptedOne) {
  Case c = tiny_coupled(1);
  RunObserver quiet;
  const RunResult single = run_coupled_case(c, fresh_dir("multi_rate_single"), quiet);
  c.run.multi_rate = true;
  const fs::path ref = fresh_dir("multi_rate_ref");
  const RunResult r0 = run_coupled_case(c, ref, quiet);
  ASSERT_TRUE(r0.completed);
  ASSERT_GT(r0.summary.eroded_elements, 0);
  EXPECT_LT(r0.cycles, single.cycles * 3 / 4) << "the shells must sub-cycle";
  const fs::path dir = fresh_dir("multi_rate");
  StopAfterCheckpoint stop(static_cast<int>(r0.cycles / 2), 7);
  ASSERT_TRUE(run_coupled_case(c, dir, stop).cancelled);
  const RunResult r2 = restart_run(dir, quiet, 2);
  EXPECT_TRUE(r2.completed);
  EXPECT_EQ(r2.cycles, r0.cycles);
  expect_same_run(ref, dir, "shell_0006.vtu");
}

TEST(Restart, StoppedRigidPlateRunRestartedEndsBitwiseAsTheUninterruptedOne) {
  Case c = io::load_case(std::string(SI_SOURCE_DIR) + "/resources/cases/wilbeck_117_coarse.toml");
  c.run.threads = 1;
  c.output.frames = true;
  RunObserver quiet;
  const fs::path ref = fresh_dir("rigid_ref");
  const RunResult r0 = run_case(c, ref, quiet);
  ASSERT_TRUE(r0.completed);
  const fs::path dir = fresh_dir("rigid");
  StopAfterCheckpoint stop(static_cast<int>(r0.cycles / 3), 11);
  ASSERT_TRUE(run_case(c, dir, stop).cancelled);
  const RunResult r2 = restart_run(dir, quiet, 2);
  EXPECT_TRUE(r2.completed);
  expect_same_run(ref, dir, "euler_0006.vti");
}

TEST(Restart, DamagedForeignAndMismatchedCheckpointsAreRefused) {
  const Case c = tiny_coupled(1);
  const fs::path dir = fresh_dir("refused");
  StopAfterCheckpoint stop(10, 1);
  ASSERT_TRUE(run_coupled_case(c, dir, stop).cancelled);
  const fs::path ck = dir / kCheckpointFile;
  const std::string good = bytes(ck);
  RunObserver quiet;
  const auto refused = [&](const std::string& text, const std::string& why) {
    io::write_file_atomic(ck, text);
    try {
      restart_run(dir, quiet);
      ADD_FAILURE() << "accepted: " << why;
    } catch (const io::CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  std::string damaged = good;
  damaged[damaged.size() / 2] ^= 0x5a;
  refused(damaged, "damaged");
  std::string foreign = good;
  foreign.replace(foreign.find("product ") + 8, 1, "X");
  refused(foreign, "another version");
  refused(good.substr(0, 20), "not a SoftImpact checkpoint"); // cut inside the header line
  refused("not a checkpoint at all\n", "not a SoftImpact checkpoint");
  // The case beside it changed: the checkpoint is of another case.
  io::write_file_atomic(ck, good);
  Case other = io::load_case((dir / "case.toml").string());
  other.projectile.velocity_m_s += 1;
  io::write_file_atomic(dir / "case.toml", io::case_to_toml(other));
  try {
    restart_run(dir, quiet);
    ADD_FAILURE() << "a checkpoint of another case was accepted";
  } catch (const io::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another case"), std::string::npos) << e.what();
  }
}

TEST(Restart, ADamagedNewestCheckpointFallsBackToThePreviousOne) {
  const Case c = tiny_coupled(1);
  RunObserver quiet;
  const fs::path ref = fresh_dir("fallback_ref");
  const RunResult r0 = run_coupled_case(c, ref, quiet);
  const fs::path dir = fresh_dir("fallback");
  struct TwoCheckpoints : RunObserver {
    int cycles = 0, polls = 0;
    bool checkpoint_requested() override { return ++cycles == 20 || cycles == 30; }
    bool cancel_requested() override { return ++polls > 35; }
  } stop;
  ASSERT_TRUE(run_coupled_case(c, dir, stop).cancelled);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.bin.prev"));
  std::string newest = bytes(dir / kCheckpointFile);
  newest[newest.size() - 3] ^= 1;
  io::write_file_atomic(dir / kCheckpointFile, newest);
  struct Log : RunObserver {
    std::string warning;
    void on_log(LogLevel l, const std::string& m) override {
      if (l == LogLevel::warning) warning = m;
    }
  } log;
  const RunResult r2 = restart_run(dir, log);
  EXPECT_NE(log.warning.find("checkpoint.bin.prev"), std::string::npos) << log.warning;
  EXPECT_EQ(r2.cycles, r0.cycles);
  EXPECT_EQ(bytes(ref / "histories.csv"), bytes(dir / "histories.csv"));
}

} // namespace
} // namespace si::driver
