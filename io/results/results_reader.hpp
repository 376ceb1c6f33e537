#pragma once
// Reads a run folder written by ResultWriter back through VTK's XML readers.
#include "core/frame.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace si::io {

/// One output time of results.pvd; a part absent at that time has an empty file name.
struct FrameEntry {
  double time_s = 0;
  std::string shell_file; ///< relative to the run folder
  std::string grid_file;
};

/// Frames listed in `run_dir/results.pvd`, sorted by time. Throws si::InputError when the file is
/// missing or not a VTK collection.
std::vector<FrameEntry> list_frames(const std::filesystem::path& run_dir);

class ResultReader {
public:
  explicit ResultReader(std::filesystem::path run_dir);
  const std::vector<FrameEntry>& frames() const { return frames_; }
  const std::filesystem::path& directory() const { return dir_; }
  /// Index of the frame whose time is nearest `time_s`.
  std::size_t nearest(double time_s) const;
  /// Loads frame `index` (time, cycle, shell and grid). Throws si::InputError on a bad file.
  Frame load(std::size_t index) const;
  /// The shell part of frame `index` alone (the Euler grid is far larger); an empty ShellFrame
  /// when the frame has none. Throws as load() does.
  ShellFrame load_shell(std::size_t index) const;

private:
  std::filesystem::path dir_;
  std::vector<FrameEntry> frames_;
};

/// What the renderer and the plots need to know about the case of a run folder, read tolerantly
/// from its resolved case.toml (missing keys keep their defaults).
struct RunInfo {
  std::string case_name;   ///< [run] name, or the folder name
  double velocity_m_s = 0; ///< [projectile] velocity_m_s; 0 when unknown
  std::string target_kind; ///< [target] kind: "rigid_plate", "plate", "half_ring" or ""
  double projectile_length_m = 0.127;
  double projectile_density_kg_m3 = 950.0;
  std::string symmetry; ///< [euler] symmetry: "none", "half", "quarter" or "" when unknown
};
RunInfo read_run_info(const std::filesystem::path& run_dir);

} // namespace si::io
