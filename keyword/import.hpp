#pragma once
// LS-DYNA keyword deck -> case (docs/keyword.md): reads the subset SoftImpact models (one
// composite shell target, the gelatin in an Euler block of multi-material ALE hexahedra, the
// penalty coupling, supports, springs and symmetry), says which keywords it ignores, and checks
// that the case rebuilds the deck's meshes.
#include "core/case.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace si::keyword {

struct ImportResult {
  Case c;
  /// "line N: *KEYWORD: why" for every keyword block not read.
  std::vector<std::string> ignored;
  /// What was derived, approximated or differs from the deck (meshes rebuilt by SoftImpact).
  std::vector<std::string> notes;
};

/// Bad input -> InputError naming `file`, the line and the field ("*MAT_NULL RO").
/// `base_dir`: where relative material paths of the $SI cards start.
ImportResult import_deck(std::string_view text, const std::string& file,
                         const std::filesystem::path& base_dir);
ImportResult import_deck_file(const std::filesystem::path& file);

} // namespace si::keyword
