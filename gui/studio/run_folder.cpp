#include "studio/run_folder.hpp"

#include "core/error.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_reader.hpp"

namespace si::studio {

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
    const si::io::ResultReader reader(dir);
    for (std::size_t i = 0; i < reader.frames().size(); ++i)
      r.frames.push_back(std::make_shared<const si::Frame>(reader.load(i)));
  } else if (!r.history) {
    throw si::InputError(dir.string(), 0, "",
                         "not a result folder (no results.pvd, no histories.csv)");
  }
  return r;
}

} // namespace si::studio
