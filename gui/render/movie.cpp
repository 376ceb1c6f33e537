#include "render/movie.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fmt/core.h>
#include <sstream>
#include <stdexcept>
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

namespace si::render {

namespace fs = std::filesystem;

fs::path find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path exe = fs::path(dir) / "ffmpeg";
    std::error_code ec;
    if (fs::is_regular_file(exe, ec) && ::access(exe.c_str(), X_OK) == 0) return exe;
  }
  return {};
}

struct MovieWriter::Theora {
  vtkNew<vtkOggTheoraWriter> writer;
  vtkNew<vtkImageData> image;
};

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
} // namespace

MovieWriter::MovieWriter(const fs::path& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string ext = path.extension().string();
  if (ext != ".ogv" && ext != ".mp4" && ext != ".gif")
    throw std::invalid_argument(path.string() + ": a movie is .ogv, .mp4 or .gif");
  if (width < 16 || height < 16 || (ext != ".gif" && (width % 2 || height % 2)))
    throw std::invalid_argument(fmt::format("{}: frame size {}x{} (even, at least 16, for {})",
                                            path.string(), width, height, ext));
  if (!(fps > 0)) throw std::invalid_argument("movie: frames per second must be > 0");
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  if (ext == ".ogv") {
    theora_ = std::make_unique<Theora>();
    theora_->image->SetDimensions(width, height, 1);
    theora_->image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    theora_->writer->SetInputData(theora_->image);
    theora_->writer->SetFileName(path.c_str());
    theora_->writer->SetRate(static_cast<int>(std::lround(fps)));
    theora_->writer->SetQuality(2); // best
    theora_->writer->SetSubsampling(0);
    theora_->writer->Start();
    return;
  }
  const fs::path ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    throw std::runtime_error(fmt::format(
        "{}: writing {} needs ffmpeg, which is not on PATH; install the Debian package 'ffmpeg' "
        "(scripts/install-deps.sh does), or write .ogv, which needs no ffmpeg",
        path.string(), ext));
  const std::string codec =
      ext == ".mp4" ? "-c:v libx264 -pix_fmt yuv420p -preset fast -crf 20 -movflags +faststart"
                    : "-vf 'split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse' "
                      "-loop 0";
  const std::string cmd = fmt::format(
      "{} -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s {}x{} -framerate {} -i - "
      "{} {}",
      quoted(ffmpeg.string()), width, height, fps, codec, quoted(path.string()));
  pipe_ = ::popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error(path.string() + ": cannot start ffmpeg");
}

MovieWriter::~MovieWriter() {
  try {
    finish();
  } catch (...) { // NOLINT(bugprone-empty-catch): a destructor must not throw
  }
}

void MovieWriter::add(const Image& f) {
  if (finished_) throw std::logic_error("movie: add after finish");
  if (f.width != width_ || f.height != height_)
    throw std::invalid_argument(
        fmt::format("movie: frame {}x{} in a {}x{} movie", f.width, f.height, width_, height_));
  if (theora_) {
    auto* px = static_cast<unsigned char*>(theora_->image->GetScalarPointer());
    for (int y = 0; y < height_; ++y) { // VTK images start at the bottom row
      const std::uint8_t* src = f.rgba.data() + 4 * static_cast<std::size_t>(height_ - 1 - y) *
                                                    static_cast<std::size_t>(width_);
      unsigned char* dst = px + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
      for (int x = 0; x < width_; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 3);
    }
    theora_->image->Modified();
    theora_->writer->Write();
  } else if (std::fwrite(f.rgba.data(), 1, f.rgba.size(), pipe_) != f.rgba.size()) {
    throw std::runtime_error(path_.string() + ": ffmpeg stopped taking frames");
  }
  ++frames_;
}

void MovieWriter::finish() {
  if (finished_) return;
  finished_ = true;
  if (theora_) {
    theora_->writer->End();
    if (theora_->writer->GetError())
      throw std::runtime_error(path_.string() + ": the Ogg Theora writer failed");
  } else if (pipe_) {
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0) throw std::runtime_error(path_.string() + ": ffmpeg failed");
  }
  if (!fs::is_regular_file(path_) || fs::file_size(path_) == 0)
    throw std::runtime_error(path_.string() + ": no movie written");
}

} // namespace si::render
