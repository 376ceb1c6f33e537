#include "io/case/file_util.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fmt/core.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace si::io {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, std::string_view action, int err) {
  throw FileError(fmt::format("cannot {} '{}': {}", action, file.string(), std::strerror(err)));
}
} // namespace

void write_file_atomic(const std::filesystem::path& file, std::string_view bytes) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  // mkstemp in the target folder: rename() is atomic only within one file system.
  std::string leaf = file.filename().string();
  leaf.insert(0, 1, '.'); // built in place: GCC 12 warns (-Wrestrict) on "." + s + "..."
  leaf.append(".tmp.XXXXXX");
  std::string tmpl = (dir / leaf).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail(file, "create a temporary file for", errno);
  const auto cleanup = [&](std::string_view action, int err) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    fail(file, action, err);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      cleanup("write", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  // mkstemp creates 0600; results should be readable like any file the user creates.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) cleanup("set permissions of", errno);
  if (::fsync(fd) != 0) cleanup("fsync", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail(file, "close", err);
  }
  if (std::rename(tmpl.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    fail(file, "rename a temporary file onto", err);
  }
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "open", errno);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(file, "read", errno);
  return ss.str();
}

} // namespace si::io
