#include "keyword/si_block.hpp"

#include "core/error.hpp"
#include "io/case/case_file.hpp"

#include <fmt/core.h>

namespace si::keyword {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

/// The value of "key = value   # comment", without the comment ('#' inside quotes is kept).
std::string strip_comment(const std::string& v) {
  bool quoted = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] == '"' && (i == 0 || v[i - 1] != '\\')) quoted = !quoted;
    if (v[i] == '#' && !quoted) return trim(v.substr(0, i));
  }
  return trim(v);
}

constexpr std::size_t kColumns = 80;
constexpr std::string_view kFirst = "$SI ", kMore = "$SI+";

} // namespace

std::vector<std::pair<std::string, std::string>> case_entries(const Case& c) {
  const std::string toml = io::case_to_toml(c);
  std::vector<std::pair<std::string, std::string>> out;
  std::string section;
  std::size_t pos = 0;
  while (pos < toml.size()) {
    std::size_t end = toml.find('\n', pos);
    if (end == std::string::npos) end = toml.size();
    const std::string line = trim(toml.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    out.emplace_back(section + "." + trim(line.substr(0, eq)), strip_comment(line.substr(eq + 1)));
  }
  return out;
}

std::string block_cards(const std::vector<std::pair<std::string, std::string>>& entries,
                        const std::set<std::string>& carded) {
  std::string s;
  for (const auto& [key, value] : entries) {
    if (carded.count(key)) continue;
    std::string text = key + " = " + value;
    std::string_view prefix = kFirst;
    const std::size_t room = kColumns - kFirst.size();
    while (true) {
      s += prefix;
      s += text.substr(0, room);
      s += '\n';
      if (text.size() <= room) break;
      text.erase(0, room);
      prefix = kMore;
    }
  }
  return s;
}

std::map<std::string, BlockEntry> read_block(const Deck& deck) {
  std::map<std::string, BlockEntry> out;
  std::string text;
  int line = 0;
  auto flush = [&] {
    if (line == 0) return;
    const auto eq = text.find('=');
    const std::string key = eq == std::string::npos ? std::string() : trim(text.substr(0, eq));
    if (key.empty())
      throw InputError(deck.file, line, "$SI", "expected \"$SI key = value\" (docs/keyword.md)");
    if (out.count(key))
      throw InputError(deck.file, line, "$SI " + key,
                       fmt::format("given twice (first on line {})", out[key].line));
    out[key] = {trim(text.substr(eq + 1)), line};
  };
  for (const Card& c : deck.si_lines) {
    if (c.text.rfind(kMore, 0) == 0) {
      if (line == 0)
        throw InputError(deck.file, c.line, "$SI+", "a continuation card without a $SI card");
      text += c.text.substr(kMore.size());
      continue;
    }
    flush();
    text = c.text.substr(kFirst.size());
    line = c.line;
  }
  flush();
  return out;
}

} // namespace si::keyword
