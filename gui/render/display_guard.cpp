// DisplayGuard: a private Xvfb for headless rendering (Debian's VTK 9.1 has no EGL/OSMesa build).
#include "render/renderer.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace si::render {
namespace {

std::string find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const std::filesystem::path candidate =
        std::filesystem::path(p.substr(start, end - start)) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return {};
}

} // namespace

DisplayGuard::DisplayGuard() {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return;
  const std::string xvfb = find_in_path("Xvfb");
  if (xvfb.empty())
    throw std::runtime_error("no DISPLAY is set and Xvfb is not installed: install the Debian "
                             "package 'xvfb' (apt-get install xvfb) or set DISPLAY");
  // -displayfd lets the server pick a free display number itself (no race with other Xvfbs) and
  // write it back only once it accepts connections.
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const std::string fd_arg = std::to_string(fds[1]);
  // -noreset: by default Xvfb resets when its last client disconnects, and a window opened
  // during the reset fails ("bad X server connection"); renders and plots open several in turn.
  const char* argv[] = {xvfb.c_str(),   "-displayfd", fd_arg.c_str(), "-screen",  "0",
                        "1600x1200x24", "-nolisten",  "tcp",          "-noreset", nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc =
      ::posix_spawn(&pid, xvfb.c_str(), &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    throw std::runtime_error("cannot start " + xvfb + ": " + std::strerror(rc));
  }
  std::string number;
  pollfd pfd{fds[0], POLLIN, 0};
  for (;;) {
    const int ready = ::poll(&pfd, 1, 15000);
    if (ready <= 0) break; // timeout
    char c = 0;
    const ssize_t n = ::read(fds[0], &c, 1);
    if (n <= 0 || c == '\n') break;
    number += c;
  }
  ::close(fds[0]);
  if (number.empty()) {
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
    throw std::runtime_error("Xvfb did not start (no display number within 15 s)");
  }
  xvfb_pid_ = pid;
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
}

DisplayGuard::~DisplayGuard() {
  if (xvfb_pid_ <= 0) return;
  ::kill(xvfb_pid_, SIGTERM);
  int status = 0;
  ::waitpid(xvfb_pid_, &status, 0);
  ::unsetenv("DISPLAY");
}

} // namespace si::render
