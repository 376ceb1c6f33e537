#pragma once
// Case files for the app, through si_io's reader and writer (one source of truth for the format,
// its ranges and its error messages).
#include "core/case.hpp"

#include <filesystem>

namespace si::studio {

/// Reads a case file; throws si::InputError naming file, line and key.
si::Case load_case_file(const std::filesystem::path& path);
/// Writes `c` as fully resolved TOML (what `softimpact run` reads back identically).
void save_case_file(const si::Case& c, const std::filesystem::path& path);
/// Runs the case reader's checks on `c` (ranges, known materials); throws si::InputError with
/// "form" as the file name.
void check_case(const si::Case& c);
/// Case{} with its default materials resolved.
si::Case default_case();
/// Reloads projectile.resolved / target.resolved from their material names (after an edit).
void resolve_projectile_material(si::Case& c);
void resolve_target_material(si::Case& c);

} // namespace si::studio
