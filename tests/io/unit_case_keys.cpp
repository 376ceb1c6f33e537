// The case-key table (io/case/case_keys.cpp) against what follows it: docs/case-format.md lists
// every key with the table's type, unit, default and accepted values (and no other), the reader
// rejects just past every bound with the table's wording, and the writer writes every key.
#include "core/error.hpp"
#include "io/case/case_file.hpp"
#include "io/case/case_keys.hpp"
#include "support_case.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using si::io::CaseKey;

namespace {

si::Case parse(const std::string& text) {
  return si::io::parse_case(text, "keys.toml", fs::path(SI_RESOURCE_DIR) / "cases");
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? std::string{} : s.substr(a, b - a + 1);
}

std::string without_backticks(std::string s) {
  std::erase(s, '`');
  return s;
}

/// The rows of the key tables of docs/case-format.md, by dotted key: the cells after the key.
std::map<std::string, std::vector<std::string>> documented_keys() {
  std::ifstream in(fs::path(SI_SOURCE_DIR) / "docs" / "case-format.md");
  const std::regex heading(R"(^#+ `\[([a-z_.]+)\]`.*)"), row(R"(^\| `([A-Za-z_0-9]+)` \|(.*)\|$)");
  std::map<std::string, std::vector<std::string>> out;
  std::string line, section;
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.starts_with("#")) section = std::regex_match(line, m, heading) ? m[1].str() : "";
    if (section.empty() || !std::regex_match(line, m, row)) continue;
    std::vector<std::string> cells;
    std::istringstream rest(m[2].str());
    for (std::string cell; std::getline(rest, cell, '|');) cells.push_back(trim(cell));
    out[section + "." + m[1].str()] = cells;
  }
  return out;
}

bool is_number(const CaseKey& k) {
  return std::holds_alternative<si::io::FieldRef<double>>(k.field) ||
         std::holds_alternative<si::io::FieldRef<int>>(k.field) ||
         std::holds_alternative<si::io::FieldRef<long long>>(k.field);
}

/// Keys whose accepted values the docs state in the table's words: numbers (and number arrays)
/// and keys with their own wording. Choices are checked name by name, free strings not at all.
bool has_accepted_text(const CaseKey& k) {
  using si::io::FieldRef;
  const bool numbers = is_number(k) ||
                       std::holds_alternative<FieldRef<std::vector<double>>>(k.field) ||
                       std::holds_alternative<FieldRef<std::array<double, 2>>>(k.field) ||
                       std::holds_alternative<FieldRef<std::array<int, 3>>>(k.field);
  return k.choices.empty() && (numbers || !k.accepted.empty());
}

} // namespace

TEST(CaseKeys, DocsListEveryKeyWithTheTablesTypeUnitDefaultAndAcceptedValues) {
  const auto docs = documented_keys();
  const si::Case defaults = parse("");
  for (const CaseKey& k : si::io::case_keys()) {
    const std::string key = k.dotted();
    SCOPED_TRACE(key);
    const auto it = docs.find(key);
    ASSERT_NE(it, docs.end()) << "no row | `" << k.key << "` | under [" << k.section << "]";
    const auto& cells = it->second; // type, unit, default, accepted
    ASSERT_EQ(cells.size(), 4u);
    EXPECT_EQ(cells[0], si::io::type_name(k));
    EXPECT_EQ(cells[1], k.unit);
    // The default: the table's note, or a TOML value that reads as the default.
    const std::string def = without_backticks(cells[2]);
    if (!k.default_note.empty()) {
      EXPECT_EQ(def, k.default_note);
    } else {
      si::Case c;
      ASSERT_NO_THROW(c = parse(fmt::format("[{}]\n{} = {}\n", k.section, k.key, def)));
      EXPECT_EQ(si::io::value_text(k, c), si::io::value_text(k, defaults)) << def;
    }
    const std::string accepted = without_backticks(cells[3]);
    for (const auto& choice : k.choices) {
      EXPECT_NE(accepted.find(fmt::format("\"{}\"", choice.name)), std::string::npos) << accepted;
    }
    if (has_accepted_text(k)) {
      EXPECT_NE(accepted.find(si::io::accepted_text(k)), std::string::npos) << accepted;
    }
  }
  for (const auto& [key, cells] : docs)
    EXPECT_NE(si::io::find_case_key(key), nullptr) << "docs list " << key << ", the table does not";
  std::ifstream in(fs::path(SI_SOURCE_DIR) / "docs" / "case-format.md");
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  EXPECT_NE(text.find("io/case/case_keys.cpp"), std::string::npos);
  EXPECT_NE(text.find("softimpact info --keys"), std::string::npos);
}

TEST(CaseKeys, TheReaderRejectsJustPastEveryBoundInTheTablesWords) {
  int checked = 0;
  for (const CaseKey& k : si::io::case_keys()) {
    if (!is_number(k)) continue;
    const bool integer = !std::holds_alternative<si::io::FieldRef<double>>(k.field);
    const auto text = [&](double v) {
      return integer ? fmt::format("{}", static_cast<long long>(v)) : fmt::format("{:.17g}", v);
    };
    std::vector<double> outside;
    if (std::isfinite(k.range.lo)) outside.push_back(k.range.lo_open ? k.range.lo : k.range.lo - 1);
    if (std::isfinite(k.range.hi)) outside.push_back(k.range.hi_open ? k.range.hi : k.range.hi + 1);
    for (const double v : outside) {
      SCOPED_TRACE(fmt::format("{} = {}", k.dotted(), text(v)));
      si::test::expect_input_error(
          [&] { parse(fmt::format("[{}]\n{} = {}\n", k.section, k.key, text(v))); }, "keys.toml", 2,
          k.dotted(), {"is out of range", "accepted: " + si::io::accepted_text(k)});
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(CaseKeys, TheWriterWritesEveryKeyInItsSection) {
  const si::Case c = si::io::default_case();
  const std::string toml = si::io::case_to_toml(c);
  for (const CaseKey& k : si::io::case_keys()) {
    const auto at = toml.find(fmt::format("\n[{}]\n", k.section));
    ASSERT_NE(at, std::string::npos) << k.section;
    const std::string body = toml.substr(at, toml.find("\n[", at + 1) - at);
    const auto line_at = body.find("\n" + std::string(k.key) + " ");
    ASSERT_NE(line_at, std::string::npos) << k.dotted() << " not written in:\n" << body;
    const std::string line = body.substr(line_at + 1, body.find('\n', line_at + 1) - line_at - 1);
    EXPECT_NE(line.find("= " + si::io::value_text(k, c) + " "), std::string::npos) << line;
    EXPECT_TRUE(line.ends_with("# " + std::string(k.comment))) << line;
  }
  EXPECT_EQ(si::io::find_case_key("target.springs.model")->key, "model");
  EXPECT_EQ(si::io::find_case_key("target.model"), nullptr);
  EXPECT_EQ(si::io::to_string(si::TargetKind::rigid_plate), "rigid_plate");
  EXPECT_EQ(si::io::to_string(si::Symmetry::quarter), "quarter");
}
