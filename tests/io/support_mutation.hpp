#pragma once
// Mutated case files (issue 13, "fuzzing as a test"): values replaced by numbers out of range,
// wrong types, garbage, empty arrays; lines dropped, doubled or cut. Shared by the reading test
// (tests/io) and the running test (tests/driver).
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace si::test {

/// `text` with 1 to 3 random edits drawn from `rng`.
std::string mutate_case_text(const std::string& text, std::mt19937_64& rng);

/// (file name, text) of every case file in `dir` whose name passes `keep`, sorted by name.
std::vector<std::pair<std::string, std::string>>
read_case_files(const std::filesystem::path& dir, bool (*keep)(const std::string&) = nullptr);

} // namespace si::test
