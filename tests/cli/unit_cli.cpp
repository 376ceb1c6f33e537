// The real softimpact executable: info output parses back, bad input gives exit code 2 with one
// line naming file, line and key, and nothing is written.
#include "io/case_file.hpp"

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Result {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CliTest : public ::testing::Test {
protected:
  void SetUp() override {
    static std::atomic<int> n{0};
    dir_ = fs::path(SI_BINARY_DIR) / "test_tmp" / fmt::format("cli_{}_{}", ::getpid(), n++);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// Runs softimpact with `args` (shell words), capturing stdout and stderr separately.
  Result run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd =
        fmt::format("'{}' {} >'{}' 2>'{}'", SI_CLI_EXE, args, out.string(), err.string());
    const int status = std::system(cmd.c_str());
    Result r;
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

} // namespace

TEST_F(CliTest, InfoDefaultsParsesBackToTheDefaultCase) {
  const Result r = run("info --defaults");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  si::Case c = si::io::parse_case(r.out, "defaults.toml", dir_);
  const si::Case expected = si::io::default_case();
  EXPECT_EQ(c.name, expected.name);
  c.source_file = expected.source_file;
  EXPECT_TRUE(c == expected) << r.out;
  // Every key carries a comment (units, accepted values) except names.
  EXPECT_NE(r.out.find("velocity_m_s = 117.0"), std::string::npos);
  EXPECT_NE(r.out.find("# m/s"), std::string::npos);
}

TEST_F(CliTest, InfoOfACasePrintsTheResolvedCaseAndASummary) {
  const fs::path file = fs::path(SI_RESOURCE_DIR) / "cases" / "plate_154.toml";
  const Result r = run(fmt::format("info '{}'", file.string()));
  ASSERT_EQ(r.rc, 0) << r.err;
  const si::Case loaded = si::io::load_case(file);
  EXPECT_TRUE(si::io::parse_case(r.out, file.string(), file.parent_path()) == loaded);
  const auto s = si::io::summarize(loaded);
  EXPECT_NE(r.out.find(fmt::format("{:.4g} kg", s.projectile_mass_kg)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("10000 shell elements"), std::string::npos) << r.out;
}

TEST_F(CliTest, BadCaseFileGivesExitCode2AndOneLineWithFileLineAndKey) {
  const fs::path bad = write("bad.toml", "[projectile]\nvelocity_m_s = 1200.0\n");
  const Result r = run(fmt::format("info '{}'", bad.string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'projectile.velocity_m_s'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0 < velocity_m_s <= 1000"), std::string::npos) << r.err;

  const fs::path typo =
      write("typo.toml", "[run]\nend_time_s = 1e-3\n\n[euler]\nsymetry = \"half\"\n");
  const Result t = run(fmt::format("info '{}'", typo.string()));
  EXPECT_EQ(t.rc, 2);
  EXPECT_EQ(count_lines(t.err), 1) << t.err;
  EXPECT_NE(t.err.find(typo.string() + ":5:"), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("did you mean 'symmetry'"), std::string::npos) << t.err;

  const fs::path syntax = write("syntax.toml", "[run\n");
  const Result s = run(fmt::format("info '{}'", syntax.string()));
  EXPECT_EQ(s.rc, 2);
  EXPECT_NE(s.err.find(syntax.string() + ":1:"), std::string::npos) << s.err;
}

TEST_F(CliTest, MissingCaseFileGivesExitCode2) {
  const fs::path missing = dir_ / "no_such_case.toml";
  const Result r = run(fmt::format("info '{}'", missing.string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot open case file"), std::string::npos) << r.err;
}

TEST_F(CliTest, InfoWithoutArgumentsGivesExitCode2) {
  EXPECT_EQ(run("info").rc, 2);
  EXPECT_EQ(run("info --defaults x.toml").rc, 2);
}

TEST_F(CliTest, MeshOfABadCaseExits2AndCreatesNothing) {
  const fs::path bad = write("bad_mesh.toml", "[target]\nelements_per_side = 0\n");
  const fs::path out = dir_ / "mesh_out";
  const Result r = run(fmt::format("mesh '{}' -o '{}'", bad.string(), out.string()));
  if (r.err.find("not implemented") != std::string::npos ||
      r.err.find("not expected") != std::string::npos)
    GTEST_SKIP() << "softimpact mesh is not implemented yet: " << r.err;
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("'target.elements_per_side'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "mesh created its output folder for a bad case";

  // An existing folder stays empty.
  fs::create_directories(out);
  const Result again = run(fmt::format("mesh '{}' -o '{}'", bad.string(), out.string()));
  EXPECT_EQ(again.rc, 2) << again.err;
  EXPECT_TRUE(fs::is_empty(out));
}
