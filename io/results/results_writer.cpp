#include "io/results/results_writer.hpp"

#include "io/case/file_util.hpp"
#include "io/results/vtk_frame.hpp"

#include <chrono>
#include <fmt/core.h>
#include <system_error>
#include <tuple>
#include <utility>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace fs = std::filesystem;

namespace si::io {
namespace {

using Clock = std::chrono::steady_clock;

// Serialise to memory, then let write_file_atomic put the bytes on disk: VTK's writers report
// failures only as an error code, while our own write names the path and errno.
void configure(vtkXMLWriter& w, bool compress) {
  w.SetDataModeToAppended();
  w.EncodeAppendedDataOff(); // raw binary: about 25 % smaller and faster than base64
  if (compress)
    w.SetCompressorTypeToZLib();
  else
    w.SetCompressorTypeToNone();
  w.SetHeaderTypeToUInt64(); // arrays over 4 GiB stay readable
  w.WriteToOutputStringOn();
}

std::string serialise(vtkXMLWriter& w, const std::string& what) {
  if (w.Write() != 1) throw WriteError("cannot serialise " + what + " (VTK XML writer failed)");
  return w.GetOutputString();
}

/// Builds a piece (`make`), serialises it with a `Writer` and writes it atomically to `file`:
/// its size in bytes and the seconds it took.
template <class Writer, class Make>
std::pair<std::size_t, double> write_piece(Make&& make, const fs::path& file, bool compress) {
  const auto t0 = Clock::now();
  auto data = make();
  vtkNew<Writer> w;
  configure(*w, compress);
  w->SetInputData(data);
  const std::string bytes = serialise(*w, file.string());
  write_file_atomic(file, bytes);
  return {bytes.size(), std::chrono::duration<double>(Clock::now() - t0).count()};
}

} // namespace

std::string pvd_text(const std::vector<PvdEntry>& entries) {
  std::string s = "<?xml version=\"1.0\"?>\n"
                  "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                  "  <Collection>\n";
  for (const auto& e : entries)
    s += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" name=\"{}\" "
                     "file=\"{}\"/>\n",
                     e.time_s, e.part, e.name, e.file);
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

ResultWriter::ResultWriter(fs::path run_dir, ResultWriterOptions options)
    : dir_(std::move(run_dir)), options_(options) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw WriteError(fmt::format("cannot create result folder {}: {} (errno {})", dir_.string(),
                                 ec.message(), ec.value()));
  if (options_.clean) {
    // Frames of an earlier run would otherwise sit beside the new ones with the same names.
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      const bool frame = (name.starts_with("shell_") && name.find(".vtu") != std::string::npos) ||
                         (name.starts_with("euler_") && name.find(".vti") != std::string::npos);
      if (frame || name == "results.pvd" || name.starts_with("results.pvd.")) fs::remove(entry, ec);
    }
  }
}

FrameWriteStats ResultWriter::write_frame(const Frame& frame) {
  FrameWriteStats stats;
  const std::string index = fmt::format("{:04d}", frames_);
  std::vector<PvdEntry> added;
  // One piece per part: its file, its size and time in the stats, its line in the collection.
  const auto piece = [&]<class Writer>(Writer*, const char* part, int id, const char* ext,
                                       auto&& make, auto& bytes, auto& seconds) {
    const std::string file = std::string(part) + "_" + index + ext;
    std::tie(bytes, seconds) = write_piece<Writer>(make, dir_ / file, options_.compress);
    added.push_back({frame.time, id, part, file});
  };
  if (frame.shell)
    piece(
        static_cast<vtkXMLUnstructuredGridWriter*>(nullptr), "shell", 0, ".vtu",
        [&] { return shell_to_vtk(*frame.shell, frame.time, frame.cycle); }, stats.shell_bytes,
        stats.shell_seconds);
  if (frame.grid)
    piece(
        static_cast<vtkXMLImageDataWriter*>(nullptr), "euler", 1, ".vti",
        [&] { return grid_to_vtk(*frame.grid, frame.time, frame.cycle); }, stats.grid_bytes,
        stats.grid_seconds);
  // Times are written in the shortest form that reads back exactly. The collection is rewritten
  // only after the frame's files are complete, so it never lists a partial frame.
  auto entries = entries_;
  entries.insert(entries.end(), added.begin(), added.end());
  write_file_atomic(pvd_path(), pvd_text(entries));
  entries_ = std::move(entries);
  ++frames_;
  return stats;
}

} // namespace si::io
