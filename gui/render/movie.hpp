#pragma once
// Movies of rendered frames: .ogv through VTK's Ogg Theora writer (vtkOggTheoraWriter), .mp4
// (H.264) and .gif through Debian's ffmpeg, fed raw RGBA frames on a pipe. No VTK in this header.
#include "render/renderer.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace si::render {

/// "ffmpeg" on PATH, or empty.
std::filesystem::path find_ffmpeg();

class MovieWriter {
public:
  /// The format is the suffix of `path`: .ogv, .mp4 or .gif. Frames must all be width x height
  /// (even numbers for .ogv and .mp4). Throws std::invalid_argument for another suffix or odd
  /// size, std::runtime_error when ffmpeg is needed and absent (naming the Debian package).
  MovieWriter(const std::filesystem::path& path, int width, int height, double fps = 10.0);
  ~MovieWriter();
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  void add(const Image& frame); ///< throws std::invalid_argument for a frame of another size
  /// Closes the file (the destructor does it too, ignoring errors). Throws std::runtime_error
  /// when the encoder failed.
  void finish();
  int frames() const { return frames_; }

private:
  struct Theora;
  std::filesystem::path path_;
  int width_, height_, frames_ = 0;
  std::unique_ptr<Theora> theora_;
  FILE* pipe_ = nullptr;
  bool finished_ = false;
};

} // namespace si::render
