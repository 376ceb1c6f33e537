// io::field_history: the value of one element or node at every frame of a run folder, read back
// exactly as written, from the files and from frames in memory; bad input names file and choices.
#include "../render/synthetic_frames.hpp"
#include "core/error.hpp"
#include "io/results/field_history.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_writer.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <functional>
#include <gtest/gtest.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace si;

namespace {

constexpr int kFrames = 5;

class FieldHistoryTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(SI_BINARY_DIR) / "test_tmp" /
           fmt::format("field_history_{}_{}", info->name(), ::getpid());
    fs::remove_all(dir_);
    io::ResultWriter w(dir_);
    // Frames 1 and 3 carry a grid too: the history reads only the shell files.
    for (int k = 0; k < kFrames; ++k) w.write_frame(test::history_frame(k, k % 2 == 1));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

} // namespace

TEST_F(FieldHistoryTest, ElementValuesAreExactlyThoseWrittenPerFrame) {
  const io::ResultReader reader(dir_);
  for (int e : {0, 37, 99}) {
    const auto h = io::field_history(reader, io::Entity::element, e, "damage_mean");
    ASSERT_EQ(h.time_s.size(), static_cast<std::size_t>(kFrames));
    EXPECT_EQ(h.unit, "1");
    EXPECT_EQ(h.column, "damage_mean");
    for (int k = 0; k < kFrames; ++k) {
      EXPECT_EQ(h.time_s[k], 5e-5 * k);
      EXPECT_EQ(h.value[k], test::history_damage(k, e)) << "element " << e << " frame " << k;
    }
  }
}

TEST_F(FieldHistoryTest, NodeComponentsAndMagnitude) {
  const io::ResultReader reader(dir_);
  // Node 60 = (i 5, j 5) of the 11 x 11 nodes: the plate centre, dented by k mm at frame k.
  const auto z = io::field_history(reader, io::Entity::node, 60, "displacement", 2);
  const auto mag = io::field_history(reader, io::Entity::node, 60, "displacement");
  EXPECT_EQ(z.column, "displacement_z");
  EXPECT_EQ(mag.column, "displacement_mag");
  EXPECT_EQ(z.unit, "m");
  ASSERT_EQ(z.value.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_NEAR(z.value[k], -1e-3 * k, 1e-15);
    // The synthetic displacement is (0.001 x, 0, -w) and x = 0 at the centre.
    EXPECT_NEAR(mag.value[k], 1e-3 * k, 1e-15);
  }
  // A corner node (x = -0.3048): magnitude = |(0.001 x, 0, -w)| with w from the Gaussian dent.
  const auto c = io::field_history(reader, io::Entity::node, 0, "displacement");
  const double x = -0.3048, r2 = 2 * x * x;
  for (int k = 0; k < kFrames; ++k) {
    const double w = 1e-3 * k * std::exp(-r2 / (0.15 * 0.15));
    EXPECT_NEAR(c.value[k], std::hypot(1e-3 * x, w), 1e-15);
  }
}

TEST_F(FieldHistoryTest, InMemoryFramesGiveTheSameHistory) {
  std::vector<Frame> frames;
  for (int k = 0; k < kFrames; ++k) frames.push_back(test::history_frame(k));
  std::vector<const Frame*> ptrs;
  for (const auto& f : frames) ptrs.push_back(&f);
  const auto mem = io::field_history(ptrs, io::Entity::element, 42, "damage_mean");
  const auto file =
      io::field_history(io::ResultReader(dir_), io::Entity::element, 42, "damage_mean");
  EXPECT_EQ(mem.time_s, file.time_s);
  EXPECT_EQ(mem.value, file.value);
}

TEST_F(FieldHistoryTest, CsvHeaderNamesFieldAndUnitAndReadsBack) {
  const auto h = io::field_history(io::ResultReader(dir_), io::Entity::element, 7, "damage_mean");
  const fs::path csv = dir_ / "h.csv";
  io::write_history_csv(csv, h.to_history());
  const History back = io::read_history_csv(csv);
  ASSERT_EQ(back.columns().size(), 2u);
  EXPECT_EQ(back.columns()[0].name, "time");
  EXPECT_EQ(back.columns()[0].unit, "s");
  EXPECT_EQ(back.columns()[1].name, "damage_mean");
  EXPECT_EQ(back.columns()[1].unit, "1");
  EXPECT_EQ(back.columns()[1].values, h.value);
}

TEST_F(FieldHistoryTest, BadInputNamesTheFileAndTheChoices) {
  const io::ResultReader reader(dir_);
  const std::string unknown =
      message([&] { io::field_history(reader, io::Entity::element, 0, "no_such"); });
  EXPECT_NE(unknown.find("shell_0000.vtu"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("damage_mean"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("failed_layers"), std::string::npos) << unknown;
  // A point field asked of an element: the element list does not offer it.
  const std::string wrong_kind =
      message([&] { io::field_history(reader, io::Entity::element, 0, "displacement"); });
  EXPECT_NE(wrong_kind.find("no element (cell) field 'displacement'"), std::string::npos)
      << wrong_kind;
  const std::string range =
      message([&] { io::field_history(reader, io::Entity::element, 100, "damage_mean"); });
  EXPECT_NE(range.find("element 100 is out of range: the shell has 100 elements (0..99)"),
            std::string::npos)
      << range;
  const std::string node =
      message([&] { io::field_history(reader, io::Entity::node, -1, "velocity"); });
  EXPECT_NE(node.find("node -1 is out of range: the shell has 121 nodes (0..120)"),
            std::string::npos)
      << node;
  const std::string comp =
      message([&] { io::field_history(reader, io::Entity::node, 0, "displacement", 3); });
  EXPECT_NE(comp.find("'--component'"), std::string::npos) << comp;
}

TEST(FieldHistory, RunWithoutShellFramesIsAnInputError) {
  const fs::path dir =
      fs::path(SI_BINARY_DIR) / "test_tmp" / fmt::format("field_history_rigid_{}", ::getpid());
  fs::remove_all(dir);
  {
    io::ResultWriter w(dir);
    Frame f = test::history_frame(1, true);
    f.shell.reset();
    w.write_frame(f);
  }
  const std::string m = message(
      [&] { io::field_history(io::ResultReader(dir), io::Entity::element, 0, "damage_mean"); });
  EXPECT_NE(m.find("no shell frames"), std::string::npos) << m;
  fs::remove_all(dir);
}
