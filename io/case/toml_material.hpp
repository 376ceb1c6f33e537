#pragma once
// Internal: the TOML form of materials, shared by material files and the inline overrides of a
// case file ([projectile.resolved], [target.resolved]).
#include "core/case.hpp"
#include "io/case/toml_reader.hpp"

#include <string>

namespace si::io::detail {
/// The TOML text of a material: `[<prefix>]` with type, name and parameters, and for null
/// materials `[<prefix>.eos]` (or `[eos]` when `eos_at_root`). Values round-trip exactly.
std::string null_material_toml(const NullMaterial& m, const std::string& prefix, bool eos_at_root);
std::string fabric58_toml(const Fabric58& m, const std::string& prefix);

/// Applies the keys present in `mat` and `eos` (may be null: no eos table) onto `m`, with range
/// checks; calls finish() on both. `complete`: a material file, where the essential keys are
/// required; otherwise (a case override) every key is optional.
void read_null_material(TableReader& mat, TableReader* eos, NullMaterial& m, bool complete);
void read_fabric58(TableReader& mat, Fabric58& m, bool complete);

/// Appends `key = value  # comment` with the comment column aligned.
void append_kv(std::string& out, std::string_view key, const std::string& value,
               std::string_view comment = {});

} // namespace si::io::detail
