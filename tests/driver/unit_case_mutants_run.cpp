// Mutated case files that load are run (issue 13: "mutated cases are read, not run" was the gap).
// 200 mutants of the coarse shipped cases (SI_MUTANTS in the environment sets another count:
// the ctest `si_driver_mutants_1000` under label `fuzz` runs 1,000) (support_mutation.hpp), each
// run for 3 cycles into its own folder. Each one ends in one of three clear ways: the 3 cycles with
// finite histories; an InputError naming the file and a line or key, before anything is written (no
// folder); or a SolverError that says why, with a summary of status "failed" in the folder. Never
// another exception, a crash, or a hang (each mutant is timed). Deterministic (fixed seed).
#include "core/error.hpp"
#include "driver/resources.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "support_mutation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace si::driver {
namespace {

/// CPU time of this process, s (the runs are single-threaded: threads = 1).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

bool coarse(const std::string& name) {
  return name.find("_coarse.toml") != std::string::npos;
}

struct Quiet : RunObserver {};

TEST(CaseMutants, EveryMutantThatLoadsRunsOrStopsWithAClearError) {
  const fs::path cases = fs::path(SI_RESOURCE_DIR) / "cases";
  const auto seeds = test::read_case_files(cases, coarse);
  ASSERT_GE(seeds.size(), 8u);
  const fs::path root = fs::path(SI_BINARY_DIR) / "test_tmp" / "case_mutants_run";
  fs::remove_all(root);
  std::mt19937_64 rng(20261218);
  int unread = 0, ran = 0, refused = 0, stopped = 0;
  double slowest_s = 0;
  std::string slowest;
  const char* env = std::getenv("SI_MUTANTS");
  const int count = env ? std::max(1, std::atoi(env)) : 200;
  for (int n = 0; n < count; ++n) {
    const auto& [name, text] = seeds[rng() % seeds.size()];
    const std::string mutated = test::mutate_case_text(text, rng);
    const std::string file = "mutant_" + std::to_string(n) + "_" + name;
    Case c;
    try {
      c = io::parse_case(mutated, file, cases);
    } catch (const InputError&) {
      ++unread; // the reading test checks these rejections
      continue;
    }
    if (const char* trace = std::getenv("SI_MUTANTS_TRACE")) { // a folder: which mutant crashed
      std::ofstream(fs::path(trace) / "last_mutant.toml") << mutated;
      std::fprintf(stderr, "%s\n", file.c_str());
    }
    c.run.max_cycles = 3;
    c.run.threads = 1;
    const fs::path dir = root / std::to_string(n);
    // A legal but big mutant (a 7 m lateral margin: 7.4e6 cells) takes long; the bound follows
    // the run's own estimate (3 of its cycles, 20x over, and the set-up of its cells).
    double limit_s = 30.0;
    try {
      const ResourceEstimate est = estimate_resources(c);
      const double extra = (est.cycles > 0 ? 20.0 * 3.0 * est.seconds_1thread / est.cycles : 0.0) +
                           1e-5 * static_cast<double>(est.cells);
      if (std::isfinite(extra)) limit_s += extra; // inf / inf for a case the check refuses

    } catch (const InputError&) {
    }
    Quiet obs;
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    try {
      const RunResult r = run_any(c, dir, obs);
      ++ran;
      EXPECT_LE(r.cycles, 3) << file;
      for (const auto& col : r.history.columns())
        for (double v : col.values) EXPECT_TRUE(std::isfinite(v)) << file << ": " << col.name;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_EQ(e.file(), file) << e.what();
      EXPECT_TRUE(e.line() > 0 || !e.key().empty()) << "no line or key: " << e.what();
      EXPECT_FALSE(fs::exists(dir)) << file << " was refused but wrote " << dir << ": " << e.what();
    } catch (const SolverError& e) {
      ++stopped;
      EXPECT_FALSE(std::string(e.what()).empty()) << file;
      std::ifstream s(dir / "summary.json");
      std::stringstream ss;
      ss << s.rdbuf();
      EXPECT_NE(ss.str().find("\"failed\""), std::string::npos)
          << file << " stopped (" << e.what() << ") without a failed summary";
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << typeid(e).name() << ": " << e.what() << "\n" << mutated;
    }
    const double s = cpu_seconds() - cpu0;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > slowest_s) slowest_s = s, slowest = file;
    // 3 cycles of a coarse case take well under a second; the hang this test found (a gelatin
    // sound speed 1e6 times too high: 1e6 Euler sub-steps a cycle) did not end at all. The bound
    // is on CPU time (a loaded machine stretched the wall time of one mutant to 42.9 s); the wall
    // time gets 10x that, for a hang that waits instead of computing.
    EXPECT_LT(s, limit_s) << file << " took " << s << " s of CPU for 3 cycles:\n" << mutated;
    EXPECT_LT(wall, 10.0 * limit_s) << file << " took " << wall << " s for 3 cycles";
  }
  std::printf("%d mutants: %d not read, %d ran 3 cycles, %d refused before writing, %d stopped "
              "with a SolverError; slowest %.2f s of CPU (%s)\n",
              count, unread, ran, refused, stopped, slowest_s, slowest.c_str());
  EXPECT_GT(ran, count / 7);
  fs::remove_all(root);
}

} // namespace
} // namespace si::driver
