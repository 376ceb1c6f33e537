#pragma once
// An existing result folder (results.pvd, histories.csv, case.toml) loaded for the results view.
#include "core/frame.hpp"
#include "core/history.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace si::studio {

struct RunFolder {
  std::filesystem::path directory;
  std::string name; ///< case name from case.toml, else the folder name
  std::vector<std::shared_ptr<const si::Frame>> frames;
  std::optional<si::History> history; ///< absent when histories.csv is missing
};

/// Loads every frame listed in results.pvd and histories.csv. Throws si::InputError when the
/// folder has neither.
RunFolder load_run_folder(const std::filesystem::path& dir);
/// histories.csv of `dir`, if present and readable.
std::optional<si::History> try_read_history(const std::filesystem::path& dir);

} // namespace si::studio
