// Mutated case files that load are run (issue 13: "mutated cases are read, not run" was the gap).
// 200 mutants of the coarse shipped cases (support_mutation.hpp), each run for 3 cycles into its
// own folder. Each one ends in one of three clear ways: the 3 cycles with finite histories; an
// InputError naming the file and a line or key, before anything is written (no folder); or a
// SolverError that says why, with a summary of status "failed" in the folder. Never another
// exception, a crash, or a hang (each mutant is timed). Deterministic (fixed seed).
#include "core/error.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "support_mutation.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace si::driver {
namespace {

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
  for (int n = 0; n < 200; ++n) {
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
    c.run.max_cycles = 3;
    c.run.threads = 1;
    const fs::path dir = root / std::to_string(n);
    Quiet obs;
    const auto t0 = std::chrono::steady_clock::now();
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
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > slowest_s) slowest_s = s, slowest = file;
    // 3 cycles of a coarse case take well under a second; the hang this test found (a gelatin
    // sound speed 1e6 times too high: 1e6 Euler sub-steps a cycle) did not end at all.
    EXPECT_LT(s, 30.0) << file << " took " << s << " s for 3 cycles:\n" << mutated;
  }
  std::printf("200 mutants: %d not read, %d ran 3 cycles, %d refused before writing, %d stopped "
              "with a SolverError; slowest %.2f s (%s)\n",
              unread, ran, refused, stopped, slowest_s, slowest.c_str());
  EXPECT_GT(ran, 30);
  fs::remove_all(root);
}

} // namespace
} // namespace si::driver
