// 1,000 mutated case files (issue 13, "fuzzing as a test"; the edits: support_mutation.hpp),
// read only; tests/driver/unit_case_mutants_run.cpp runs them. Each one is either a clear
// rejection (an InputError naming the file, and a line or a key) or a case that loads, and a case
// that loads writes a case_to_toml that reads back to the same case. Never another exception, a
// crash or a hang. Deterministic (fixed seed).
#include "core/error.hpp"
#include "io/case/case_file.hpp"
#include "support_mutation.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <random>
#include <string>

namespace fs = std::filesystem;

namespace si::io {
namespace {

TEST(CaseMutations, EveryMutatedCaseIsAClearRejectionOrACaseThatRoundTrips) {
  const auto seeds = test::read_case_files(fs::path(SI_RESOURCE_DIR) / "cases");
  ASSERT_GE(seeds.size(), 20u);
  std::mt19937_64 rng(20261217);
  int rejected = 0, loaded = 0;
  const fs::path base = fs::path(SI_RESOURCE_DIR) / "cases";
  for (int n = 0; n < 1000; ++n) {
    const auto& [name, text] = seeds[rng() % seeds.size()];
    const std::string mutated = test::mutate_case_text(text, rng);
    const std::string file = "mutant_" + std::to_string(n) + "_" + name;
    try {
      const Case c = parse_case(mutated, file, base);
      ++loaded;
      const std::string written = case_to_toml(c);
      EXPECT_EQ(case_to_toml(parse_case(written, file, base)), written)
          << file << " does not read back as itself:\n"
          << mutated;
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_EQ(e.file(), file) << e.what();
      EXPECT_TRUE(e.line() > 0 || !e.key().empty()) << "no line or key: " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << typeid(e).name() << ": " << e.what() << "\n" << mutated;
    }
  }
  std::printf("1000 mutated cases: %d rejected with file and line or key, %d loaded and round-"
              "tripped\n",
              rejected, loaded);
  EXPECT_GT(rejected, 300);
  EXPECT_GT(loaded, 50);
}

} // namespace
} // namespace si::io
