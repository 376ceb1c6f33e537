#pragma once
// Shared by the keyword tests: shipped cases and decks exported from them.
#include "core/case.hpp"

#include <string>

namespace si::keyword::test {

/// resources/cases/<name>.toml, resolved, with no source file (as an import gives it).
Case shipped_case(const std::string& name);

/// Replaces the first occurrence of `from` (which must occur) by `to`.
std::string replace_once(std::string text, const std::string& from, const std::string& to);

/// The 1-based line number of the first line that starts with `prefix` (0 when none).
int line_of(const std::string& text, const std::string& prefix);

/// The text of line `line` (1-based).
std::string line_text(const std::string& text, int line);

} // namespace si::keyword::test
