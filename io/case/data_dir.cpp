#include "io/case/data_dir.hpp"

#include "io/case/file_util.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

namespace si::io {

namespace {

bool holds_materials(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "materials", ec);
}

} // namespace

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("SI_DATA_DIR"); env && *env) {
    const std::filesystem::path dir(env);
    if (!holds_materials(dir))
      throw FileError("SI_DATA_DIR = " + dir.string() +
                      ": no materials/ folder there (it must name SoftImpact's data folder, "
                      "the source tree's resources/ or <prefix>/share/softimpact)");
    return dir;
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::filesystem::path dir = ec ? std::filesystem::current_path() : exe.parent_path();
  for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    const std::filesystem::path candidate = dir / "share" / "softimpact";
    if (holds_materials(candidate)) return candidate;
    if (dir == dir.root_path()) break;
  }
  throw FileError("SoftImpact's data folder (materials/, cases/, reference/) was not found as "
                  "share/softimpact next to or above " +
                  (ec ? std::string("the working folder") : exe.string()) +
                  "; set SI_DATA_DIR to it");
}

} // namespace si::io
