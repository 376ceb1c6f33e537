#include "support_case.hpp"

#include "core/error.hpp"

#include <atomic>
#include <fmt/core.h>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace si::test {

TempDir::TempDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::path(SI_BINARY_DIR) / "test_tmp" /
          fmt::format("{}_{}_{}", tag, ::getpid(), counter++);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
  const auto p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

void expect_input_error(const std::function<void()>& f, const std::string& file, int line,
                        const std::string& key, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no si::InputError thrown (expected key '" << key << "')";
  } catch (const si::InputError& e) {
    const std::string what = e.what();
    SCOPED_TRACE(what);
    EXPECT_TRUE(e.file().size() >= file.size() &&
                e.file().compare(e.file().size() - file.size(), file.size(), file) == 0)
        << "file '" << e.file() << "' does not end with '" << file << "'";
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(what.find(file), std::string::npos) << "message does not name the file";
    if (line > 0) {
      EXPECT_NE(what.find(":" + std::to_string(line) + ":"), std::string::npos)
          << "message does not give the line";
    }
    if (!key.empty()) {
      EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << "no key in message";
    }
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "missing: " << p;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line";
  }
}

} // namespace si::test
