// `softimpact mesh`: files written, numbers printed, bad input refused with exit 2 and no output.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

const fs::path exe = fs::path(SI_BINARY_DIR) / "cli" / "softimpact";

struct Result {
  int rc;
  std::string out;
};

Result run(const std::string& args) {
  const std::string cmd = exe.string() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Result r{-1, {}};
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::path(SI_BINARY_DIR) / "test_output" / "meshing_cli" / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

class CliMesh : public ::testing::Test {
protected:
  void SetUp() override {
    if (!fs::exists(exe)) GTEST_SKIP() << "softimpact not built: " << exe;
  }
};

TEST_F(CliMesh, WritesTargetAndProjectileAndPrintsQuality) {
  const auto dir = fresh_dir("plate");
  const auto r =
      run("mesh " + std::string(SI_SOURCE_DIR) + "/resources/cases/plate_154_coarse.toml -o " +
          dir.string() + " --projectile-size 0.01");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::file_size(dir / "target.vtu") > 1000);
  EXPECT_TRUE(fs::file_size(dir / "projectile.vtu") > 1000);
  EXPECT_NE(r.out.find("400 quads"), std::string::npos) << r.out; // 20 x 20
  EXPECT_NE(r.out.find("min scaled Jacobian 1.000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tets"), std::string::npos) << r.out;
}

TEST_F(CliMesh, BadInputExits2AndWritesNothing) {
  const auto dir = fresh_dir("bad");
  const auto bad = fs::path(SI_BINARY_DIR) / "test_output" / "meshing_cli" / "bad.toml";
  std::ofstream(bad) << "[target]\nkind = \"plate\"\nelements_per_side = -3\n";
  auto r = run("mesh " + bad.string() + " -o " + dir.string());
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("elements_per_side"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir));
  r = run("mesh " + (dir.parent_path() / "missing.toml").string() + " -o " + dir.string());
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir));
  r = run("mesh " + std::string(SI_SOURCE_DIR) + "/resources/cases/plate_154_coarse.toml -o " +
          dir.string() + " --projectile-size -1");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir));
}

} // namespace
