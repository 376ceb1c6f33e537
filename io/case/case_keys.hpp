#pragma once
// The case keys, listed once (solver/io/case_keys.cpp): section, key, unit, type, accepted
// range, enum alternatives, help and the field of si::Case that each one sets. The case reader
// validates with it, case_to_toml writes it, `softimpact info --keys` prints it, Studio's case
// form builds its inputs from it and a unit test holds docs/case-format.md to it. The defaults
// stay in si::Case (solver/core/case.hpp). Not in the table: the material cards
// ([projectile.resolved], [target.resolved]; see material_file.hpp) and the checks that span
// several keys (they stay in the reader, case_file.cpp).
#include "core/case.hpp"

#include <array>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace si::io {

/// The accepted range of a number (each element of a number array): lo < or <= value < or <= hi.
/// An infinite bound is no bound; no bound at all is "any finite number".
struct KeyRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;
  /// The reader's wording: "> 0", ">= 1", "in (0, 1]", "any finite number".
  std::string text() const;
};

/// One alternative of a choice key: its TOML string and the value it stands for (the enum's
/// value, or the position for a string field with a fixed set of values).
struct KeyChoice {
  std::string_view name;
  int value;
};

/// Reaches one field of a Case, for reading and writing. One alternative per field type.
template <class T>
struct FieldRef {
  T& (*get)(Case&);
  const T& (*cget)(const Case&);
};
/// An enum field, through its integer value (the enum types differ, the code does not).
struct EnumRef {
  int (*get)(const Case&);
  void (*set)(Case&, int);
};
using FieldAccess = std::variant<FieldRef<double>, FieldRef<int>, FieldRef<long long>,
                                 FieldRef<bool>, FieldRef<std::string>, EnumRef,
                                 FieldRef<std::array<double, 2>>, FieldRef<std::array<int, 3>>,
                                 FieldRef<std::vector<double>>, FieldRef<std::vector<std::string>>>;

struct CaseKey {
  std::string_view section{}; ///< "run", "target.springs"
  std::string_view key{};     ///< "end_time_s"
  /// SI unit as docs/case-format.md writes it: "s", "m", "kg/m^3", "1" (a ratio), "-" (a count,
  /// a name, a flag).
  std::string_view unit{};
  FieldAccess field{};
  KeyRange range{};                     ///< numbers and number arrays
  std::span<const KeyChoice> choices{}; ///< strings from a fixed set (enums)
  bool empty_ok = false;                ///< a string that may be ""
  /// Replaces the generated accepted text (in the reader's message too, for numbers).
  std::string_view accepted{};
  /// A check of the value read beyond its range ("" = fine, else the message); runs right after
  /// the key is read, so the first bad key of a file is still the one reported.
  std::string (*check)(const Case&) = nullptr;
  std::string_view label{}; ///< short name for a form: "End time", "Threads (0 = all)"
  std::string_view help{};  ///< one sentence for `info --keys`, tooltips and the docs
  /// The comment case_to_toml writes after the value (verbatim: the resolved output of the
  /// shipped cases must not change).
  std::string_view comment{};
  /// The default when it is not the value of Case{} alone ("the case file's stem").
  std::string_view default_note{};

  std::string dotted() const; ///< "run.end_time_s"
};

/// std::visit helper: one lambda per FieldAccess alternative.
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>; // clang 14 has no aggregate deduction (the fuzz build)

/// Every key, in the order of case_to_toml (sections run, projectile, target, target.springs,
/// euler, coupling, output; keys as the reader reads them).
std::span<const CaseKey> case_keys();
/// The key named `dotted` ("target.springs.model"), or nullptr.
const CaseKey* find_case_key(std::string_view dotted);

/// "float", "integer", "boolean", "string", "[float, float]", "[int, int, int]", "[float, ...]",
/// "[string, ...]" (the docs' type column).
std::string_view type_name(const CaseKey& k);
/// The value of `k` in `c` as TOML text, exactly as case_to_toml writes it.
std::string value_text(const CaseKey& k, const Case& c);
/// The default as text: default_note, or value_text of Case{}.
std::string default_text(const CaseKey& k);
/// What the reader accepts: `accepted`, the alternatives ("\"a\" or \"b\""), the range, or
/// "true or false" / "a non-empty string" / "any string".
std::string accepted_text(const CaseKey& k);
/// The name of a choice value ("" when none has it).
std::string_view choice_name(const CaseKey& k, int value);
/// The keys of one section, in order.
std::vector<const CaseKey*> section_keys(std::string_view section);

/// The table as text for `softimpact info --keys`: one line per key (dotted key, type, unit,
/// default, accepted, help).
std::string case_keys_text();

} // namespace si::io
