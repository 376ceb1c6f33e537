// 1,000 mutated case files (issue 13, "fuzzing as a test"): values of the shipped cases replaced
// by numbers out of range, wrong types, garbage, empty arrays; lines dropped, doubled or cut.
// Each one is either a clear rejection (an InputError naming the file, and a line or a key) or a
// case that loads, and a case that loads writes a case_to_toml that reads back to the same case.
// Never another exception, a crash or a hang. Deterministic (fixed seed).
#include "core/error.hpp"
#include "io/case/case_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace si::io {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::string mutate(const std::string& text, std::mt19937_64& rng) {
  static const std::vector<std::string> values = {
      "0",          "-1",       "1e300",      "-1e-300", "nan", "inf",   "\"\"",
      "\"x\"",      "true",     "[]",         "[1, 2]",  "{}",  "1e-30", "2147483648",
      "0.5",        "\"none\"", "[[1]]",      "-0.0",    "7",   "1e9",   "\"../../etc/passwd\"",
      "[\"a\", 1]", "=",        "\"\\u0000\""};
  auto lines = lines_of(text);
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < edits && !lines.empty(); ++k) {
    const std::size_t i = rng() % lines.size();
    std::string& l = lines[i];
    switch (rng() % 6) {
    case 0:
    case 1:
    case 2: { // a value replaced
      const auto eq = l.find('=');
      if (eq != std::string::npos) l = l.substr(0, eq + 1) + " " + values[rng() % values.size()];
      break;
    }
    case 3:
      lines.erase(lines.begin() + static_cast<long>(i));
      break;
    case 4:
      lines.insert(lines.begin() + static_cast<long>(i), l);
      break; // a key twice
    default:
      l = l.substr(0, rng() % (l.size() + 1));
      break; // cut
    }
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(CaseMutations, EveryMutatedCaseIsAClearRejectionOrACaseThatRoundTrips) {
  std::vector<std::pair<std::string, std::string>> seeds;
  for (const auto& e : fs::directory_iterator(fs::path(SI_RESOURCE_DIR) / "cases")) {
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    seeds.emplace_back(e.path().filename().string(), ss.str());
  }
  ASSERT_GE(seeds.size(), 20u);
  std::mt19937_64 rng(20261217);
  int rejected = 0, loaded = 0;
  const fs::path base = fs::path(SI_RESOURCE_DIR) / "cases";
  for (int n = 0; n < 1000; ++n) {
    const auto& [name, text] = seeds[rng() % seeds.size()];
    const std::string mutated = mutate(text, rng);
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
