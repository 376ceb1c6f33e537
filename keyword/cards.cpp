#include "keyword/cards.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/core.h>

namespace si::keyword {
namespace {

constexpr std::size_t kMaxColumns = 80;

/// "1.5e+10" -> "1.5e10", "5e-05" -> "5e-5": Fortran reads both, and the columns are scarce.
std::string compact_exponent(std::string s) {
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mant = s.substr(0, e), ex = s.substr(e + 1);
  std::string sign;
  if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
    if (ex[0] == '-') sign = "-";
    ex.erase(0, 1);
  }
  while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
  return mant + "e" + sign + ex;
}

/// A real needs a '.' or an exponent to be read as one ("154" under F10.0 is fine, but a
/// reader that sees an integer may take it for one).
std::string with_point(std::string s) {
  if (s.find_first_of(".eEnN") == std::string::npos) s += '.';
  return s;
}

bool reads_back(const std::string& s, double v) {
  double back = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), back);
  return ec == std::errc() && p == s.data() + s.size() && back == v;
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

} // namespace

std::string real_field(double v, int width, bool* exact) {
  if (exact) *exact = true;
  if (v == 0.0) return "0.0";
  const auto w = static_cast<std::size_t>(width);
  // Shortest round trip first, then fixed precisions from the most digits down.
  std::string best;
  double best_err = 0;
  for (const std::string& s : {with_point(compact_exponent(fmt::format("{}", v))),
                               with_point(compact_exponent(fmt::format("{:e}", v)))})
    if (s.size() <= w && reads_back(s, v)) return s;
  // Fewest digits first; the most precise text that fits when none is exact.
  for (int p = 0; p <= 17; ++p)
    for (const std::string& s : {with_point(compact_exponent(fmt::format("{:.{}e}", v, p))),
                                 with_point(fmt::format("{:.{}f}", v, p))}) {
      if (s.size() > w) continue;
      if (reads_back(s, v)) return s;
      double b = 0;
      std::from_chars(s.data(), s.data() + s.size(), b);
      if (best.empty() || std::abs(b - v) < best_err) best = s, best_err = std::abs(b - v);
    }
  if (exact) *exact = false;
  if (best.empty())
    throw std::invalid_argument(fmt::format("{} does not fit {} columns", v, width));
  return best;
}

CardWriter& CardWriter::i(long long v, int width) {
  const std::string s = fmt::format("{:>{}}", v, width);
  if (fmt::format("{}", v).size() >= static_cast<std::size_t>(width)) // keep a blank before it
    throw std::invalid_argument(fmt::format("{} does not fit {} columns", v, width));
  line_ += s;
  return *this;
}

CardWriter& CardWriter::r(double v, int width, bool* exact) {
  bool ok = true;
  // One column fewer than the field: a blank always separates it from the field before.
  line_ += fmt::format("{:>{}}", real_field(v, width - 1, &ok), width);
  if (exact && !ok) *exact = false;
  return *this;
}

CardWriter& CardWriter::s(std::string_view v, int width) {
  line_ += fmt::format("{:<{}}", v.substr(0, static_cast<std::size_t>(width)), width);
  return *this;
}

CardWriter& CardWriter::blank(int width) {
  line_.append(static_cast<std::size_t>(width), ' ');
  return *this;
}

Deck split_deck(std::string_view text, const std::string& file) {
  Deck d;
  d.file = file;
  int line_no = 0;
  bool started = false;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\t') != std::string::npos)
      throw InputError(file, line_no, "", "tab character: fixed-format cards need spaces");
    if (line.size() > kMaxColumns)
      throw InputError(
          file, line_no, "",
          fmt::format("line has {} columns; a keyword card has at most 80", line.size()));
    if (line.rfind("$SI ", 0) == 0 || line.rfind("$SI+", 0) == 0) {
      d.si_lines.push_back({line_no, line});
      continue;
    }
    if (!line.empty() && line[0] == '$') continue;
    if (!line.empty() && line[0] == '*') {
      std::string name = upper(trim(line.substr(1)));
      if (!started && name != "KEYWORD" && name.rfind("KEYWORD ", 0) != 0)
        throw InputError(file, line_no, "*" + name, "a keyword deck starts with *KEYWORD");
      started = true;
      if (name == "END") return d;
      d.keywords.push_back({name, line_no, {}});
      continue;
    }
    // A blank card inside a keyword is a card of defaults (LS-DYNA reads it so).
    if (!started && trim(line).empty()) continue;
    if (!started)
      throw InputError(file, line_no, "", "data before *KEYWORD: a keyword deck starts with it");
    d.keywords.back().cards.push_back({line_no, line});
  }
  if (!started) throw InputError(file, 0, "", "no *KEYWORD line: not a keyword deck");
  return d;
}

FieldReader::FieldReader(const Deck& deck, const Keyword& kw, const Card& card)
    : deck_(deck), kw_(kw), card_(card) {
  if (card.text.find(',') == std::string::npos) return;
  free_format_ = true;
  std::size_t a = 0;
  while (true) {
    const std::size_t b = card.text.find(',', a);
    free_.push_back(trim(std::string_view(card.text).substr(a, b - a)));
    if (b == std::string::npos) break;
    a = b + 1;
  }
}

std::string FieldReader::text(int index, int col, int width) const {
  if (free_format_)
    return static_cast<std::size_t>(index) < free_.size() ? free_[static_cast<std::size_t>(index)]
                                                          : std::string();
  const auto c = static_cast<std::size_t>(col);
  if (c >= card_.text.size()) return {};
  return trim(std::string_view(card_.text).substr(c, static_cast<std::size_t>(width)));
}

void FieldReader::fail(std::string_view name, const std::string& why) const {
  throw InputError(deck_.file, card_.line, fmt::format("*{} {}", kw_.name, name), why);
}

long long FieldReader::i(int index, int col, int width, std::string_view name,
                         long long def) const {
  const std::string s = text(index, col, width);
  if (s.empty()) return def;
  long long v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) {
    // An integer written as a real ("1." or "2.0") is accepted when it is whole.
    double d = 0;
    const auto [q, ec2] = std::from_chars(s.data(), s.data() + s.size(), d);
    if (ec2 == std::errc() && q == s.data() + s.size() && d == std::floor(d) && std::abs(d) < 1e15)
      return static_cast<long long>(d);
    fail(name, fmt::format("'{}' (columns {}-{}) is not an integer", s, col + 1, col + width));
  }
  return v;
}

double FieldReader::r(int index, int col, int width, std::string_view name, double def) const {
  std::string s = text(index, col, width);
  if (s.empty()) return def;
  // Fortran's double-precision exponent letter (1.5D+10) and a leading '+'.
  std::replace(s.begin(), s.end(), 'D', 'e');
  std::replace(s.begin(), s.end(), 'd', 'e');
  if (s[0] == '+') s.erase(0, 1);
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    fail(name, fmt::format("'{}' (columns {}-{}) is not a number", text(index, col, width), col + 1,
                           col + width));
  return v;
}

} // namespace si::keyword
