#include "driver/farm.hpp"

#include "core/error.hpp"
#include "driver/checkpoint.hpp"
#include "driver/summary.hpp"
#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "io/results/history_io.hpp"

#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace fs = std::filesystem;

namespace si::driver {
namespace {

ThresholdProbe not_completed() {
  ThresholdProbe p;
  p.completed = false;
  return p;
}

struct Farm {
  const FarmOptions& o;
  RunObserver& obs;

  pid_t spawn(const Case& c, const fs::path& folder) const {
    fs::create_directories(folder);
    const std::string text = io::case_to_toml(c);
    // A run stopped after a checkpoint (a SIGTERM, a time limit, a crash of the machine) of
    // this very case goes on from it; any other starts afresh.
    std::error_code ec;
    const bool restart = fs::is_regular_file(folder / kCheckpointFile, ec) &&
                         fs::is_regular_file(folder / "case.toml", ec) &&
                         io::read_file(folder / "case.toml") == text;
    if (!restart) io::write_file_atomic(folder / "case.toml", text);
    const std::string log = (folder / "log.txt").string();
    const std::string threads = std::to_string(o.threads);
    std::vector<std::string> args =
        restart
            ? std::vector<std::string>{o.exe.string(),  "run",       "--restart",
                                       folder.string(), "--threads", threads}
            : std::vector<std::string>{
                  o.exe.string(), "run",  (folder / "case.toml").string(), "-o", folder.string(),
                  "--threads",    threads};
    if (restart)
      obs.on_log(LogLevel::info,
                 fmt::format("{} {}: continues from its checkpoint", o.what, c.name));
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(),
                                     O_WRONLY | O_CREAT | (restart ? O_APPEND : O_TRUNC), 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, o.exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
      throw std::runtime_error(fmt::format("cannot start {}: {}", o.exe.string(), strerror(rc)));
    return pid;
  }

  /// The outcome of a child that exited with `status`; sets `failure` when it failed.
  ThresholdProbe reap(const fs::path& folder, int status, std::string& failure) const {
    std::error_code ec;
    if (!fs::is_regular_file(folder / "summary.json", ec)) {
      if (failure.empty())
        failure = fmt::format("{} in {} ended (status {}) without summary.json; see log.txt",
                              o.what, folder.string(), status);
      return not_completed();
    }
    const RunSummary S = summary_from_json(io::read_summary_json(folder / "summary.json"));
    ThresholdProbe p = probe_from_summary(S);
    if (S.status == "failed" && failure.empty())
      failure = fmt::format("{}: {}", folder.filename().string(), S.error.value_or("failed"));
    return p;
  }
};

} // namespace

std::vector<ThresholdProbe> run_farm(const std::vector<Case>& cases,
                                     const std::vector<fs::path>& dirs, const FarmOptions& o,
                                     RunObserver& obs, const ThresholdProbeDone& done) {
  if (o.exe.empty()) throw InputError("", 0, "--jobs", "a process farm needs the executable");
  const Farm farm{o, obs};
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, o.jobs));
  std::vector<ThresholdProbe> out(cases.size(), not_completed());
  std::vector<std::pair<pid_t, std::size_t>> running;
  std::size_t next = 0;
  bool cancelled = false;
  std::string failure;
  while (next < cases.size() || !running.empty()) {
    while (!cancelled && failure.empty() && next < cases.size() && running.size() < jobs) {
      running.emplace_back(farm.spawn(cases[next], dirs[next]), next);
      ++next;
    }
    if (!cancelled && obs.cancel_requested()) {
      cancelled = true;
      for (const auto& [pid, i] : running) kill(pid, SIGTERM);
    }
    if ((cancelled || !failure.empty()) && running.empty()) break;
    bool reaped = false;
    for (std::size_t k = 0; k < running.size(); ++k) {
      int status = 0;
      if (waitpid(running[k].first, &status, WNOHANG) != running[k].first) continue;
      const std::size_t i = running[k].second;
      out[i] = farm.reap(dirs[i], status, failure);
      if (!cancelled && failure.empty()) done(i, out[i]);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      reaped = true;
      break;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!failure.empty() && !cancelled) throw SolverError(failure);
  return out;
}

} // namespace si::driver
