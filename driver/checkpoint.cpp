#include "driver/checkpoint.hpp"

#include "driver/run_common.hpp"

#include <fmt/core.h>
#include <sstream>

namespace si::driver {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + '\n';
  return s;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) v.push_back(line);
  return v;
}

} // namespace

void write_checkpoint(const std::filesystem::path& file, const std::string& case_text, Run& run,
                      double next_out_s, double wall_s, const io::ResultWriter* writer) {
  io::CheckpointWriter w;
  w("case", case_text);
  w("loop.next_out_s", next_out_s);
  w("run.wall_s", wall_s);
  // The frames written so far (results.pvd lists them; the next one gets the next index).
  std::vector<double> times;
  std::vector<int> parts;
  std::vector<std::string> names, files;
  if (writer)
    for (const auto& e : writer->entries())
      times.push_back(e.time_s), parts.push_back(e.part), names.push_back(e.name),
          files.push_back(e.file);
  w("frames.count", static_cast<std::uint64_t>(writer ? writer->frames_written() : 0));
  w("frames.times", times);
  w("frames.parts", parts);
  w("frames.names", join(names));
  w("frames.files", join(files));
  // The histories, column by column.
  std::vector<std::string> cols, units;
  for (const auto& c : run.hist.columns()) cols.push_back(c.name), units.push_back(c.unit);
  w("history.columns", join(cols));
  w("history.units", join(units));
  for (const auto& c : run.hist.columns()) w("history.values", c.values);
  run.write_state(w);
  w.finish(file);
}

Resume read_checkpoint(io::CheckpointReader& r, const std::string& case_text, Run& run) {
  const std::filesystem::path& file = r.file();
  std::string text;
  r("case", text);
  if (text != case_text)
    throw io::CheckpointError(fmt::format(
        "{}: a checkpoint of another case than the run folder's case.toml", file.string()));
  Resume res;
  r("loop.next_out_s", res.next_out_s);
  r("run.wall_s", run.wall_before_s);
  std::uint64_t frames = 0;
  std::vector<double> times;
  std::vector<int> parts;
  std::string names, files;
  r("frames.count", frames);
  r("frames.times", times);
  r("frames.parts", parts);
  r("frames.names", names);
  r("frames.files", files);
  const auto nv = split(names), fv = split(files);
  if (nv.size() != times.size() || fv.size() != times.size() || parts.size() != times.size())
    throw io::CheckpointError(fmt::format("{}: inconsistent frame list", file.string()));
  for (std::size_t i = 0; i < times.size(); ++i)
    res.entries.push_back({times[i], parts[i], nv[i], fv[i]});
  res.frames = static_cast<std::size_t>(frames);
  std::string cols, units;
  r("history.columns", cols);
  r("history.units", units);
  const auto cv = split(cols), uv = split(units);
  if (cv.size() != uv.size())
    throw io::CheckpointError(fmt::format("{}: inconsistent history columns", file.string()));
  std::vector<HistoryColumn> hc;
  for (std::size_t i = 0; i < cv.size(); ++i) {
    hc.push_back({cv[i], uv[i], {}});
    r("history.values", hc.back().values);
  }
  try {
    run.hist = History::from_columns(std::move(hc));
  } catch (const std::logic_error& e) {
    throw io::CheckpointError(fmt::format("{}: {}", file.string(), e.what()));
  }
  run.read_state(r);
  r.finish();
  return res;
}

} // namespace si::driver
