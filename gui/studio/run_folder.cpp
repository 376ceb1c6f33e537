#include "studio/run_folder.hpp"

#include "core/error.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_reader.hpp"

namespace si::studio {
namespace {
// Frames kept after use: the one shown, its neighbours while stepping, a compared one.
constexpr std::size_t kCachedFrames = 4;
} // namespace

std::optional<si::History> try_read_history(const std::filesystem::path& dir) {
  const auto file = dir / "histories.csv";
  if (!std::filesystem::exists(file)) return std::nullopt;
  try {
    return si::io::read_history_csv(file);
  } catch (const std::exception&) {
    return std::nullopt; // being rewritten by a running solver, or damaged: plots stay as they are
  }
}

RunFolder load_run_folder(const std::filesystem::path& dir) {
  RunFolder r;
  r.directory = dir;
  r.name = si::io::read_run_info(dir).case_name;
  if (r.name.empty()) r.name = dir.filename().string();
  r.history = try_read_history(dir);
  if (std::filesystem::exists(dir / "results.pvd")) {
    r.frames = si::io::FrameSet::open(dir, kCachedFrames);
    // Cheap checks now (a stat per file; the files are read when shown): a missing frame file
    // is an error at open, as with the eager load. The frame shown first is read here, so a
    // damaged one fails the open too; a damaged later one is reported when shown.
    for (const auto& e : r.frames.reader()->frames())
      for (const auto* f : {&e.shell_file, &e.grid_file})
        if (!f->empty() && !std::filesystem::is_regular_file(dir / *f))
          throw si::InputError((dir / *f).string(), 0, "",
                               "frame file listed in results.pvd is missing");
    if (!r.frames.empty()) (void)r.frames.at(r.frames.size() - 1);
  } else if (!r.history) {
    throw si::InputError(dir.string(), 0, "",
                         "not a result folder (no results.pvd, no histories.csv)");
  }
  return r;
}

} // namespace si::studio
