#pragma once
// The frames of a run as the app holds them: either all in memory (a live run, a preview) or
// read lazily from a result folder: opening reads results.pvd only (times and file names), a
// frame's files are read when it is first asked for, and the last few are kept in a small cache.
// Copies share the frames and the cache.
#include "core/frame.hpp"
#include "io/results/results_reader.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

namespace si::io {

class FrameSet {
public:
  FrameSet(); ///< empty, in memory
  explicit FrameSet(std::vector<std::shared_ptr<const Frame>> held);
  /// The frame index of `run_dir/results.pvd`; no frame file is read. `cache` frames (>= 1) are
  /// kept after use. Throws si::InputError as ResultReader does.
  static FrameSet open(const std::filesystem::path& run_dir, std::size_t cache = 4);

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  double time(std::size_t i) const;
  /// Index of the frame nearest `time_s` (0 for an empty set).
  std::size_t nearest(double time_s) const;
  /// Frame `i`, read on first use for a lazy set (si::InputError on a bad file); out of range
  /// -> std::out_of_range.
  std::shared_ptr<const Frame> at(std::size_t i) const;
  /// Appends a frame (in-memory sets only: std::logic_error for a lazy one).
  void push_back(std::shared_ptr<const Frame> frame);

  bool lazy() const;
  /// The folder's reader for a lazy set (the histories over files read only the shell files),
  /// nullptr for an in-memory one.
  const ResultReader* reader() const;
  /// Frame files read so far (each frame read counts once per read; a cache hit does not).
  std::size_t reads() const;
  /// Frames in memory now: all for an in-memory set, at most the cache size for a lazy one.
  std::size_t resident() const;

private:
  struct State;
  std::shared_ptr<State> s_;
};

} // namespace si::io
