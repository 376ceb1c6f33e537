#pragma once
// Shared helpers of the io tests: temporary folders and checks on si::InputError.
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>

namespace si::test {

/// A fresh empty folder under the build tree, removed when the object goes away.
class TempDir {
public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const;

private:
  std::filesystem::path path_;
};

/// Runs `f`, expects an si::InputError whose file ends with `file`, whose line and key are as
/// given, and whose message (what()) contains each of `parts`. Records gtest failures.
void expect_input_error(const std::function<void()>& f, const std::string& file, int line,
                        const std::string& key, std::initializer_list<std::string> parts);

} // namespace si::test
