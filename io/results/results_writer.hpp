#pragma once
// Writes a run's frames as a ParaView time series (docs/results.md): shell_NNNN.vtu, euler_NNNN.vti
// and results.pvd. Every file is written to a temporary name and renamed, and results.pvd is
// rewritten after each frame, so a run killed at any moment leaves a folder whose .pvd lists only
// complete, readable frames.
#include "core/frame.hpp"
#include "io/case/file_util.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace si::io {

/// A result file could not be written (disk full, permissions); the message names path and errno.
using WriteError = FileError;

struct ResultWriterOptions {
  bool compress = true; ///< zlib-compressed binary appended data (ParaView reads it directly)
  bool clean = true;    ///< remove frames and results.pvd of an earlier run in the same folder
};

struct FrameWriteStats {
  std::size_t shell_bytes = 0, grid_bytes = 0; ///< file sizes on disk
  double shell_seconds = 0, grid_seconds = 0;  ///< wall time to serialise and write each file
};

/// One entry of results.pvd.
struct PvdEntry {
  double time_s = 0;
  int part = 0;     ///< 0 shell, 1 euler
  std::string name; ///< "shell" | "euler"
  std::string file; ///< relative to the run folder
};

class ResultWriter {
public:
  /// Creates `run_dir` if needed. Throws WriteError when it cannot.
  explicit ResultWriter(std::filesystem::path run_dir, ResultWriterOptions options = {});

  /// Writes the frame's parts (whichever are present) and rewrites results.pvd.
  FrameWriteStats write_frame(const Frame& frame);

  /// Continues a run folder whose first `frames` frames (listed by `entries`) are written: the
  /// next frame gets the next index and results.pvd lists them all (a restarted run).
  void resume(std::vector<PvdEntry> entries, std::size_t frames) {
    entries_ = std::move(entries);
    frames_ = frames;
  }
  std::size_t frames_written() const { return frames_; }
  const std::filesystem::path& directory() const { return dir_; }
  std::filesystem::path pvd_path() const { return dir_ / "results.pvd"; }
  const std::vector<PvdEntry>& entries() const { return entries_; }

private:
  std::filesystem::path dir_;
  ResultWriterOptions options_;
  std::vector<PvdEntry> entries_;
  std::size_t frames_ = 0;
};

/// The text of a .pvd collection listing `entries` (one DataSet per part per time).
std::string pvd_text(const std::vector<PvdEntry>& entries);

} // namespace si::io
