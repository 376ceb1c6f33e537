#pragma once
// Material files (resources/materials/*.toml, format in docs/case-format.md):
//   [material] type = "null" | "fabric58", name, parameters (SI units)
//   [eos]      type = "linear_polynomial" (c0..c6) | "gruneisen"   (null materials only)
// Fabric58 keys are the LS-DYNA MAT 58 card names in lower case (ea, eb, prba, ...).
#include "core/case.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace si::io {

/// Reads a null (fluid-like) material with its EOS. Bad input -> si::InputError.
NullMaterial load_null_material(const std::filesystem::path& file);
/// Reads a MAT 58 fabric card. Bad input -> si::InputError.
Fabric58 load_fabric58(const std::filesystem::path& file);

/// Writes a material file (atomically) that load_null_material reads back identically.
/// `header_comment` may span lines; each line is written as a '#' comment at the top.
void write_null_material(const std::filesystem::path& file, const NullMaterial& m,
                         const std::string& header_comment);
void write_fabric58(const std::filesystem::path& file, const Fabric58& m,
                    const std::string& header_comment);

std::string_view to_string(EosKind k);
} // namespace si::io
