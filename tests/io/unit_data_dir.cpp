// The data folder is found at run time: $SI_DATA_DIR first, else share/softimpact next to or
// above the executable (the build folder's link to resources/), never a compiled-in path.
#include "io/case/data_dir.hpp"
#include "io/case/file_util.hpp"

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace fs = std::filesystem;

namespace {

struct EnvGuard {
  EnvGuard() { unsetenv("SI_DATA_DIR"); }
  ~EnvGuard() { unsetenv("SI_DATA_DIR"); }
};

} // namespace

TEST(DataDir, FoundNextToTheBuildWithoutTheEnvironment) {
  EnvGuard env;
  const fs::path d = si::io::data_dir();
  EXPECT_TRUE(fs::is_regular_file(d / "materials" / "triax_table1.toml")) << d;
  EXPECT_TRUE(fs::is_regular_file(d / "reference" / "wilbeck-theory.csv")) << d;
  // The test runs from the build folder: the folder found is its share/softimpact.
  EXPECT_EQ(fs::weakly_canonical(d.parent_path().parent_path()),
            fs::weakly_canonical(fs::path(SI_BINARY_DIR)));
}

TEST(DataDir, EnvironmentOverridesAndIsChecked) {
  EnvGuard env;
  const fs::path tmp = fs::path(SI_BINARY_DIR) / "test_tmp" / "data_dir";
  fs::remove_all(tmp);
  fs::create_directories(tmp / "materials");
  setenv("SI_DATA_DIR", tmp.c_str(), 1);
  EXPECT_EQ(si::io::data_dir(), tmp);
  fs::remove_all(tmp / "materials");
  try {
    (void)si::io::data_dir();
    FAIL() << "a folder without materials/ was accepted";
  } catch (const si::io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("SI_DATA_DIR"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(tmp.string()), std::string::npos) << e.what();
  }
}
