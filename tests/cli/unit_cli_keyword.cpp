// softimpact export-keyword / import-keyword, the real executable: the deck written imports back
// into a case file equal to the original's resolved form; a bad deck exits 2 with one line naming
// the file, line and field, and writes nothing.
#include "io/case/case_file.hpp"

#include <cstdlib>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Outcome {
  int rc = -1;
  std::string out, err;
};

class KeywordCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::path(SI_BINARY_DIR) / "test_tmp" / fmt::format("cli_keyword_{}", ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Outcome run(const std::string& args) const {
    const fs::path out = dir_ / "out.txt", err = dir_ / "err.txt";
    const std::string cmd =
        fmt::format("'{}' {} >'{}' 2>'{}'", SI_CLI_EXE, args, out.string(), err.string());
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  fs::path dir_;
};

TEST_F(KeywordCli, ExportThenImportGivesTheResolvedCaseBack) {
  const std::string src = std::string(SI_RESOURCE_DIR) + "/cases/plate_springs_154_coarse.toml";
  const fs::path deck = dir_ / "model.k", back = dir_ / "back.toml";
  const Outcome e = run(fmt::format("export-keyword '{}' -o '{}'", src, deck.string()));
  ASSERT_EQ(e.rc, 0) << e.err;
  EXPECT_EQ(slurp(deck).rfind("*KEYWORD\n", 0), 0u);
  const Outcome i = run(fmt::format("import-keyword '{}' -o '{}'", deck.string(), back.string()));
  ASSERT_EQ(i.rc, 0) << i.err;
  EXPECT_NE(i.out.find("0 keyword(s) ignored"), std::string::npos) << i.out;
  si::Case a = si::io::load_case(src), b = si::io::load_case(back);
  a.source_file = b.source_file = "";
  EXPECT_EQ(si::io::case_to_toml(b), si::io::case_to_toml(a));
}

TEST_F(KeywordCli, ABadDeckExitsTwoNamingFileLineAndField) {
  const fs::path deck = dir_ / "bad.k", out = dir_ / "case.toml";
  std::ofstream(deck) << "*KEYWORD\n*CONTROL_TERMINATION\n    0.0014       abc\n*END\n";
  const Outcome r = run(fmt::format("import-keyword '{}' -o '{}'", deck.string(), out.string()));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find(deck.string() + ":3: '*CONTROL_TERMINATION ENDCYC': 'abc' (columns 11-20) "
                                       "is not an integer"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

} // namespace
