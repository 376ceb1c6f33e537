#pragma once
// Fixed-format LS-DYNA cards: writing fields in their columns and reading them back with errors
// that name the file, line and field. Free of any knowledge of what a keyword means.
#include <string>
#include <string_view>
#include <vector>

namespace si::keyword {

/// The shortest text of `v` that fits `width` columns and reads back exactly, else the most
/// precise one that fits (the caller learns which through `exact`). Always holds a '.' or an
/// exponent, so Fortran F/E input reads it as a real.
std::string real_field(double v, int width, bool* exact = nullptr);

/// One card being written: fields appended left to right, each right-justified in its columns.
class CardWriter {
public:
  /// An integer field (`width` columns).
  CardWriter& i(long long v, int width = 10);
  /// A real field; `exact` (optional) is cleared when the field rounds `v`.
  CardWriter& r(double v, int width = 10, bool* exact = nullptr);
  /// A left-justified text field (titles, headings); cut at `width`.
  CardWriter& s(std::string_view v, int width);
  /// Empty fields (the keyword's default).
  CardWriter& blank(int width = 10);
  const std::string& str() const { return line_; }

private:
  std::string line_;
};

/// One data card of a deck, as read: its 1-based line number and text (no line end).
struct Card {
  int line = 0;
  std::string text;
};

/// One keyword block: "*NAME" (upper case, without '*' and trailing blanks), its line and cards.
struct Keyword {
  std::string name;
  int line = 0;
  std::vector<Card> cards;
};

/// A deck split into keywords. `si_lines`: the "$SI " comment cards (SoftImpact's own keys,
/// docs/keyword.md), with their lines; other comment cards are dropped.
struct Deck {
  std::string file;
  std::vector<Keyword> keywords;
  std::vector<Card> si_lines;
};

/// Splits `text` into keywords. InputError (file, line) for a tab, a line over 80 columns, a
/// deck that does not start with *KEYWORD or data before it; text after *END is ignored.
Deck split_deck(std::string_view text, const std::string& file);

/// Reads the fields of one card. Fixed format: field n spans the columns given; free format (a
/// card with commas): field n is the n-th comma-separated value. Blank fields give the default.
class FieldReader {
public:
  FieldReader(const Deck& deck, const Keyword& kw, const Card& card);
  /// Field `index` (0-based) at columns [col, col + width).
  long long i(int index, int col, int width, std::string_view name, long long def = 0) const;
  double r(int index, int col, int width, std::string_view name, double def = 0) const;
  /// The field's text, trimmed.
  std::string text(int index, int col, int width) const;
  /// Same, for cards of equal fields: field n at columns [n * width, (n + 1) * width).
  long long i(int index, std::string_view name, long long def = 0, int width = 10) const {
    return i(index, index * width, width, name, def);
  }
  double r(int index, std::string_view name, double def = 0, int width = 10) const {
    return r(index, index * width, width, name, def);
  }
  [[noreturn]] void fail(std::string_view name, const std::string& why) const;
  int line() const { return card_.line; }

private:
  const Deck& deck_;
  const Keyword& kw_;
  const Card& card_;
  std::vector<std::string> free_;
  bool free_format_ = false;
};

} // namespace si::keyword
