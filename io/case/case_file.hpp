#pragma once
// Case files (TOML, docs/case-format.md): reading with full validation, material resolution and
// writing back. Keys mirror the fields of si::Case (solver/core/case.hpp) exactly.
#include "core/case.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

namespace si::io {

/// Reads, validates and resolves a case file. The case name is the file stem unless [run] name
/// is set; materials are loaded into projectile.resolved and target.resolved (a bare name means
/// resources/materials/<name>.toml, a path is relative to the case file), then the inline
/// [projectile.resolved] / [target.resolved] tables override them key by key.
/// Every bad input -> si::InputError(file, line, key, message).
Case load_case(const std::filesystem::path& file);

/// Same from text; `file_name_for_messages` names the file in errors (and gives the default
/// case name), `base_dir` is where relative material paths start.
Case parse_case(std::string_view text, const std::string& file_name_for_messages,
                const std::filesystem::path& base_dir);

/// The fully resolved case as TOML, every key written with a unit comment; parse_case of the
/// result gives back an identical Case (materials included, inline, so the text stands alone).
std::string case_to_toml(const Case& c);

/// Case{} with the default materials loaded from resources/materials (what a case file with no
/// keys gives): the content of `softimpact info --defaults`.
Case default_case();

/// The material file a `material` value names: a bare name (no '/' and no ".toml") is
/// data_dir()/materials/<name>.toml, anything else a path relative to `base_dir`.
std::filesystem::path material_path(const std::string& material,
                                    const std::filesystem::path& base_dir);

/// Quick figures for `softimpact info` (estimates: the mesher and the Euler set-up decide).
struct CaseSummary {
  double projectile_mass_kg = 0;
  double kinetic_energy_J = 0;
  double momentum_N_s = 0;
  long long target_elements = 0;    ///< shell quads
  double target_element_size_m = 0; ///< nominal edge length
  long long euler_cells = 0;        ///< estimated from margins, cell size and symmetry
  std::array<long long, 3> euler_cell_counts{0, 0, 0};
};
CaseSummary summarize(const Case& c);

std::string_view to_string(TargetKind k);
std::string_view to_string(BoundaryKind k);
std::string_view to_string(ImpactLocation k);
std::string_view to_string(Symmetry k);

} // namespace si::io
