#pragma once
// An existing result folder (results.pvd, histories.csv, case.toml) loaded for the results view.
#include "core/frame.hpp"
#include "core/history.hpp"
#include "io/results/frame_set.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace si::studio {

struct RunFolder {
  std::filesystem::path directory;
  std::string name;                   ///< case name from case.toml, else the folder name
  si::io::FrameSet frames;            ///< lazy: read from the folder as they are shown
  std::optional<si::History> history; ///< absent when histories.csv is missing
};

/// Reads histories.csv and the frame index of results.pvd (no frame file: they are read when
/// shown, the last few cached). Every listed frame file must exist, and the last frame is read
/// (si::InputError otherwise). Throws si::InputError when the
/// folder has neither.
RunFolder load_run_folder(const std::filesystem::path& dir);
/// histories.csv of `dir`, if present and readable.
std::optional<si::History> try_read_history(const std::filesystem::path& dir);

} // namespace si::studio
