#pragma once
// Strict, typed reading of one TOML table: every key read is checked for type and range, and
// finish() rejects the keys nobody read (with the nearest valid key as a suggestion). Every
// failure is an si::InputError naming the file, the line of the offending key, the dotted key,
// the value given and what is accepted. Shared by the case and material readers.
#include "core/error.hpp"

#include <array>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <utility>
#include <vector>

namespace si::io::detail {

/// A range check on a number: `ok(value)` and the text shown when it fails ("> 0", "in (0, 1]").
struct NumberCheck {
  std::function<bool(double)> ok;
  std::string accepted;
};
NumberCheck any_number();
NumberCheck positive();     ///< > 0
NumberCheck non_negative(); ///< >= 0
NumberCheck non_positive(); ///< <= 0
NumberCheck at_least(double lo);
/// lo < x <= hi (open_lo), lo <= x <= hi (closed), lo < x < hi (open), ...
NumberCheck range(double lo, double hi, bool lo_open, bool hi_open);

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate nearest to `key`, or "" when none is reasonably close.
std::string nearest(std::string_view key, const std::vector<std::string>& candidates);
/// "a, b or c"
std::string join_alternatives(const std::vector<std::string>& names, std::string_view last_sep);
/// A node's value as it appears in a message (strings quoted, arrays shortened).
std::string describe_value(const toml::node& node);
/// "float", "integer", "string", "table", ...
std::string type_name(const toml::node& node);
/// A double written so that TOML reads back the identical value (shortest round-trip form).
std::string format_double(double v);
/// A TOML basic string literal with escapes.
std::string quote(std::string_view s);

class TableReader {
public:
  /// `prefix` is the dotted path of the table ("" for the root), `line` its header line.
  TableReader(const toml::table& table, std::string file, std::string prefix);

  bool has(std::string_view key) const { return table_.contains(key); }
  /// Fails when `key` is absent ("required key missing; accepted: <accepted>").
  void require(std::string_view key, std::string_view accepted) const;
  /// Marks `key` as known; returns its node or nullptr when absent.
  const toml::node* get(std::string_view key);

  bool read(std::string_view key, double& out, const NumberCheck& check = any_number());
  bool read(std::string_view key, int& out, const NumberCheck& check = any_number());
  bool read(std::string_view key, long long& out, const NumberCheck& check = any_number());
  bool read(std::string_view key, bool& out);
  /// `allowed` empty = any non-empty string.
  bool read(std::string_view key, std::string& out, const std::vector<std::string>& allowed = {},
            bool allow_empty = false);
  bool read(std::string_view key, std::vector<double>& out,
            const NumberCheck& check = any_number());
  bool read(std::string_view key, std::vector<std::string>& out);
  template <std::size_t N>
  bool read(std::string_view key, std::array<double, N>& out,
            const NumberCheck& check = any_number()) {
    std::vector<double> v;
    if (!read_fixed(key, v, N, check)) return false;
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return true;
  }
  template <std::size_t N>
  bool read(std::string_view key, std::array<int, N>& out,
            const NumberCheck& check = any_number()) {
    std::vector<double> v;
    if (!read_fixed(key, v, N, check, true)) return false;
    for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<int>(v[i]);
    return true;
  }
  /// An enum given by name; `names` maps the accepted strings to values.
  template <class E>
  bool read_enum(std::string_view key, E& out,
                 std::initializer_list<std::pair<std::string_view, E>> names) {
    std::vector<std::string> allowed;
    for (const auto& [n, e] : names) allowed.emplace_back(n);
    std::string s;
    if (!read(key, s, allowed)) return false;
    for (const auto& [n, e] : names)
      if (n == s) out = e;
    return true;
  }
  /// A sub-table (marked known); nullptr when absent; error when the key is not a table.
  const toml::table* table(std::string_view key);

  /// Throws for the first key that was never read (unknown key), with a suggestion.
  void finish() const;

  /// An InputError at `node`'s line for `key` (relative to this table).
  [[noreturn]] void fail(std::string_view key, const toml::node* node,
                         const std::string& message) const;
  std::string full_key(std::string_view key) const;
  const std::string& file() const { return file_; }
  const toml::table& raw() const { return table_; }

private:
  /// The array at `key`; nullptr when absent; a failure naming `expected` when not an array.
  const toml::array* array_at(std::string_view key, std::string_view expected);
  bool read_fixed(std::string_view key, std::vector<double>& out, std::size_t n,
                  const NumberCheck& check, bool integers = false);
  double number(std::string_view key, const toml::node& node, const NumberCheck& check,
                bool integer_only) const;

  const toml::table& table_;
  std::string file_;
  std::string prefix_;
  std::vector<std::string> known_;
};

/// Parses TOML text; syntax errors become InputError with the file and line.
toml::table parse_toml(std::string_view text, const std::string& file_for_messages);
/// Reads a whole file; a missing or unreadable file is an InputError (`what` names the role,
/// e.g. "case file"), reported against `ref_file`/`ref_line`/`ref_key` when given.
std::string read_text_file(const std::string& path, std::string_view what,
                           const std::string& ref_file = {}, int ref_line = 0,
                           const std::string& ref_key = {});

int line_of(const toml::node* node);

} // namespace si::io::detail
