// histories.csv, summary.json and atomic writes.
#include "core/error.hpp"
#include "io/case/file_util.hpp"
#include "io/results/history_io.hpp"
#include "support_case.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
} // namespace

TEST(HistoryCsv, RoundTripIsBitExactWithUnitsInTheHeader) {
  si::test::TempDir dir("csv");
  si::History h;
  h.add_column("time", "s");
  h.add_column("wall_force", "N");
  h.add_column("ratio", "1");
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double inf = std::numeric_limits<double>::infinity();
  h.append({0.0, 1.0 / 3.0, -0.0});
  h.append({1e-300, 123456789.123456789, tiny});
  h.append({2.5e-6, -inf, std::nextafter(1.0, 2.0)});
  h.append({3.0, std::numeric_limits<double>::quiet_NaN(), 0.1 + 0.2});
  const fs::path f = dir.path() / "histories.csv";
  si::io::write_history_csv(f, h);
  const std::string text = slurp(f);
  EXPECT_EQ(text.substr(0, text.find('\n')), "time [s],wall_force [N],ratio [1]");
  const si::History back = si::io::read_history_csv(f);
  ASSERT_EQ(back.rows(), h.rows());
  ASSERT_EQ(back.columns().size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(back.columns()[j].name, h.columns()[j].name);
    EXPECT_EQ(back.columns()[j].unit, h.columns()[j].unit);
    for (std::size_t i = 0; i < h.rows(); ++i) {
      const double a = h.columns()[j].values[i], b = back.columns()[j].values[i];
      if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(b));
      } else {
        EXPECT_EQ(std::signbit(a), std::signbit(b));
        EXPECT_EQ(a, b) << i << "," << j;
      }
    }
  }
}

TEST(HistoryCsv, BadRowIsAnInputErrorWithTheLine) {
  si::test::TempDir dir("csvbad");
  const auto f = dir.write("h.csv", "time [s],force [N]\n0,1\n1,abc\n");
  si::test::expect_input_error([&] { si::io::read_history_csv(f); }, "h.csv", 3, "force",
                               {"'abc' is not a number"});
  const auto g = dir.write("g.csv", "time [s],force [N]\n0,1,2\n");
  si::test::expect_input_error([&] { si::io::read_history_csv(g); }, "g.csv", 2, "",
                               {"3 values", "2 columns"});
}

TEST(SummaryJson, DottedKeysBecomeNestedObjects) {
  si::test::TempDir dir("json");
  si::Summary s;
  s.set("penetrated", true);
  s.set("peak_force_N", 12345.5);
  s.set("energy.error_rel", 1e-4);
  s.set("energy.total_J", 5560.25);
  s.set("run.cycles", 1234LL);
  s.set("run.case", std::string("plate_154"));
  s.set("energy.nan_value", std::numeric_limits<double>::quiet_NaN());
  const fs::path f = dir.path() / "summary.json";
  si::io::write_summary_json(f, s);
  const auto j = si::io::read_summary_json(f);
  EXPECT_EQ(j.at("penetrated").get<bool>(), true);
  EXPECT_EQ(j.at("peak_force_N").get<double>(), 12345.5);
  EXPECT_EQ(j.at("energy").at("error_rel").get<double>(), 1e-4);
  EXPECT_EQ(j.at("energy").at("total_J").get<double>(), 5560.25);
  EXPECT_TRUE(j.at("energy").at("nan_value").is_null());
  EXPECT_EQ(j.at("run").at("cycles").get<long long>(), 1234);
  EXPECT_EQ(j.at("run").at("case").get<std::string>(), "plate_154");
}

TEST(SummaryJson, ValueAndGroupWithTheSameNameIsRejected) {
  si::Summary s;
  s.set("energy", 1.0);
  s.set("energy.total_J", 2.0);
  EXPECT_THROW(si::io::summary_to_json(s), std::invalid_argument);
}

TEST(SummaryJson, BadJsonIsAnInputErrorWithTheLine) {
  si::test::TempDir dir("jsonbad");
  const auto f = dir.write("s.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n");
  si::test::expect_input_error([&] { si::io::read_summary_json(f); }, "s.json", 3, "",
                               {"JSON syntax error"});
}

TEST(FileUtil, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  si::test::TempDir dir("atomic");
  const fs::path f = dir.path() / "a.txt";
  si::io::write_file_atomic(f, "first");
  EXPECT_EQ(slurp(f), "first");
  const std::string big(1 << 20, 'x');
  si::io::write_file_atomic(f, big);
  EXPECT_EQ(slurp(f), big);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::owner_read, fs::perms::owner_read);
}

TEST(FileUtil, AtomicWriteFailureNamesThePathAndTheReason) {
  si::test::TempDir dir("atomicbad");
  const fs::path f = dir.path() / "missing_folder" / "a.txt";
  try {
    si::io::write_file_atomic(f, "x");
    ADD_FAILURE() << "no FileError";
  } catch (const si::io::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(f.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(f));
}
