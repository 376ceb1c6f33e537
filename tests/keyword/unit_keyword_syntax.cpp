// The written deck is valid fixed-format keyword input, as LS-DYNA's manual and OpenRadioss's
// LS-DYNA reader (its Keyword971 card formats: %10d / %10lg fields, *NODE %8d%16lg x3, elements
// %8d x 10) lay it out: *KEYWORD first, *END last, no tabs, at most 80 columns, comment cards
// with '$', and every numeric field right-justified in its own columns with a blank before it.
#include "keyword/export.hpp"
#include "support_keyword.hpp"

#include <charconv>
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

namespace si::keyword {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string s; std::getline(in, s);) v.push_back(s);
  return v;
}

/// Field widths of a keyword's data cards (the manual's; 8 fields of 10 when not listed).
std::vector<int> widths(const std::string& kw) {
  if (kw == "NODE") return {8, 16, 16, 16, 8, 8};
  if (kw == "ELEMENT_SHELL" || kw == "ELEMENT_SOLID") return std::vector<int>(10, 8);
  if (kw == "ELEMENT_DISCRETE") return {8, 8, 8, 8, 8, 16, 8, 16};
  return std::vector<int>(8, 10);
}

/// Cards of text (headings, titles) rather than fields: the first card of these keywords.
bool text_card(const std::string& kw, std::size_t card) {
  return kw == "TITLE" || (card == 0 && (kw == "PART" || kw.ends_with("_TITLE")));
}

bool is_number(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

/// "" when every field of `card` is blank or a number right-justified in its columns with a
/// blank column before it, else what is wrong.
std::string check_fields(const std::string& card, const std::vector<int>& w) {
  std::size_t col = 0;
  for (std::size_t f = 0; f < w.size() && col < card.size(); col += w[f], ++f) {
    const std::string slice = card.substr(col, static_cast<std::size_t>(w[f]));
    const auto a = slice.find_first_not_of(' ');
    if (a == std::string::npos) continue;
    const std::string value = slice.substr(a);
    if (!is_number(value)) return fmt::format("field {} '{}' is not a number", f + 1, slice);
    if (slice.size() < static_cast<std::size_t>(w[f]))
      return fmt::format("field {} '{}' ends before its column {}", f + 1, slice, col + w[f]);
    if (a == 0) return fmt::format("field {} '{}' touches the field before it", f + 1, slice);
  }
  if (col < card.size()) return fmt::format("text after the last field at column {}", col + 1);
  return {};
}

/// Checks the deck; returns the keywords in the order written with their card counts.
std::vector<std::pair<std::string, std::size_t>> check_deck(const std::string& deck) {
  const auto lines = lines_of(deck);
  EXPECT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "*KEYWORD");
  EXPECT_EQ(lines.back(), "*END");
  std::vector<std::pair<std::string, std::size_t>> kws;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string& l = lines[n];
    const std::size_t line = n + 1;
    EXPECT_EQ(l.find('\t'), std::string::npos) << "line " << line;
    EXPECT_LE(l.size(), 80u) << "line " << line << ": " << l;
    EXPECT_FALSE(l.empty()) << "line " << line;
    if (l.empty() || l[0] == '$') continue;
    if (l[0] == '*') {
      EXPECT_EQ(l.find(' '), std::string::npos) << "line " << line << ": " << l;
      kws.emplace_back(l.substr(1), 0);
      continue;
    }
    if (kws.empty()) {
      ADD_FAILURE() << "line " << line << ": data before the first keyword";
      continue;
    }
    auto& [kw, cards] = kws.back();
    if (!text_card(kw, cards)) {
      const std::string why = check_fields(l, widths(kw));
      EXPECT_EQ(why, "") << "line " << line << " (*" << kw << "): '" << l << "'";
    }
    ++cards;
  }
  return kws;
}

TEST(KeywordSyntax, EveryCardIsFixedFormatInItsColumns) {
  for (const char* name :
       {"plate_154_coarse", "plate_springs_154_coarse", "halfring_side_130_coarse"}) {
    Case c = test::shipped_case(name);
    c.euler.symmetry =
        std::string(name) == "halfring_side_130_coarse" ? Symmetry::none : Symmetry::quarter;
    const auto kws = check_deck(export_deck(c));
    std::map<std::string, std::size_t> cards; // fixed-size keywords: the manual's card count
    for (const auto& [kw, n] : kws) cards[kw] = n;
    EXPECT_EQ(cards["MAT_LAMINATED_COMPOSITE_FABRIC_TITLE"], 8u) << name; // title + 7
    EXPECT_EQ(cards["MAT_NULL_TITLE"], 2u) << name;
    EXPECT_EQ(cards["EOS_LINEAR_POLYNOMIAL"], 2u) << name;
    EXPECT_EQ(cards["SECTION_SHELL"], 3u) << name; // 2 + one card of up to 8 angles
    EXPECT_EQ(cards["CONTROL_TERMINATION"], 1u) << name;
    EXPECT_EQ(cards["CONTROL_TIMESTEP"], 1u) << name;
    EXPECT_EQ(cards["INITIAL_VOLUME_FRACTION_GEOMETRY"], 3u) << name;
    EXPECT_EQ(cards["CONSTRAINED_LAGRANGE_IN_SOLID_TITLE"], 4u) << name; // id + 3
    EXPECT_EQ(cards["ALE_MULTI-MATERIAL_GROUP"], 2u) << name;
    EXPECT_EQ(cards["PART"], 2u) << name;
    for (const char* kw :
         {"TITLE", "NODE", "ELEMENT_SHELL", "ELEMENT_SOLID", "SECTION_SOLID", "MAT_VACUUM",
          "SET_NODE_LIST_TITLE", "BOUNDARY_SPC_SET", "DATABASE_BINARY_D3PLOT"})
      EXPECT_GT(cards[kw], 0u) << name << ": *" << kw;
  }
}

TEST(KeywordSyntax, TheRigidPlateDeckIsTheGridWithItsWall) {
  const auto kws = check_deck(export_deck(test::shipped_case("wilbeck_117_coarse")));
  std::map<std::string, std::size_t> cards;
  for (const auto& [kw, n] : kws) cards[kw] += n;
  EXPECT_EQ(cards.count("ELEMENT_SHELL"), 0u);
  EXPECT_EQ(cards.count("CONSTRAINED_LAGRANGE_IN_SOLID_TITLE"), 0u);
  EXPECT_EQ(cards["INITIAL_VOLUME_FRACTION_GEOMETRY"], 3u);
  EXPECT_EQ(cards["MAT_NULL_TITLE"], 2u);
  EXPECT_GT(cards["ELEMENT_SOLID"], 0u);
  // The wall, and the two mirror planes of the quarter model: three constrained node sets.
  std::size_t spc = 0;
  for (const auto& [kw, n] : kws) spc += kw == "BOUNDARY_SPC_SET";
  EXPECT_EQ(spc, 3u);
}

TEST(KeywordSyntax, TheCheckCatchesMisplacedFields) {
  EXPECT_EQ(check_fields("         1    1538.6", std::vector<int>(8, 10)), "");
  EXPECT_NE(check_fields("        1     1538.6", std::vector<int>(8, 10)), ""); // not justified
  EXPECT_NE(check_fields("1234567890   1538.6", std::vector<int>(8, 10)), "");  // touching
  EXPECT_NE(check_fields("         1      abc", std::vector<int>(8, 10)), "");
  EXPECT_NE(check_fields("         11538.6", std::vector<int>(8, 10)), ""); // left-justified
}

} // namespace
} // namespace si::keyword
