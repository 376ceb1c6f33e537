#pragma once
// Small file helpers shared by every writer of si_io.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace si::io {

/// A file could not be written or read (disk full, permissions, missing folder). The message
/// names the path and the system's reason.
class FileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes `bytes` to `file` so that readers see either the old file or the complete new one:
/// a temporary file in the same folder, fsync, then rename over `file`. The folder must exist.
/// Throws FileError with the path and errno text on failure (the temporary file is removed).
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes);

/// The whole content of `file`; FileError when it cannot be read.
std::string read_file(const std::filesystem::path& file);

} // namespace si::io
