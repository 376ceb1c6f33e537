// io::FrameSet: a result folder opens by its index alone, a frame's files are read on first use,
// the cache keeps only the last few, and what comes back is what was written.
#include "../render/synthetic_frames.hpp"
#include "core/error.hpp"
#include "io/case/file_util.hpp"
#include "io/results/frame_set.hpp"
#include "io/results/results_writer.hpp"

#include <filesystem>
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace si;

namespace {

fs::path write_run(const char* name, int frames) {
  const fs::path dir =
      fs::path(SI_BINARY_DIR) / "test_tmp" / fmt::format("frame_set_{}_{}", name, ::getpid());
  fs::remove_all(dir);
  io::ResultWriter w(dir);
  for (int k = 0; k < frames; ++k) w.write_frame(test::history_frame(k, k % 2 == 1));
  return dir;
}

} // namespace

TEST(FrameSet, OpensByTheIndexAndReadsAFrameOnFirstUseOnly) {
  const fs::path dir = write_run("lazy", 6);
  const auto set = io::FrameSet::open(dir, 2);
  EXPECT_TRUE(set.lazy());
  ASSERT_EQ(set.size(), 6u);
  EXPECT_EQ(set.reads(), 0u); // the times come from results.pvd alone
  EXPECT_EQ(set.resident(), 0u);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(set.time(k), 5e-5 * k);
  EXPECT_EQ(set.nearest(1.4e-4), 3u);
  const auto f4 = set.at(4);
  EXPECT_EQ(set.reads(), 1u);
  EXPECT_EQ(set.at(4), f4); // a cache hit: the same frame, not read again
  EXPECT_EQ(set.reads(), 1u);
  // The values written come back.
  const auto ref = test::history_frame(4);
  ASSERT_TRUE(f4->shell.has_value());
  EXPECT_EQ(f4->shell->cell_fields[0].name, "damage_mean");
  for (std::size_t e = 0; e < ref.shell->quads.size(); ++e)
    EXPECT_EQ(f4->shell->cell_fields[0].values[e], test::history_damage(4, static_cast<int>(e)));
  EXPECT_FALSE(f4->grid.has_value());
  EXPECT_TRUE(set.at(3)->grid.has_value());
  // Capacity 2: walking the frames keeps two in memory; the evicted 4 is read again.
  for (std::size_t k = 0; k < 6; ++k) (void)set.at(k);
  EXPECT_EQ(set.resident(), 2u);
  const std::size_t before = set.reads();
  (void)set.at(0);
  EXPECT_EQ(set.reads(), before + 1);
  // A frame still held elsewhere outlives its cache slot.
  EXPECT_EQ(f4->time, 5e-5 * 4);
  EXPECT_THROW((void)set.at(6), std::out_of_range);
  auto copy = set;
  EXPECT_THROW(copy.push_back(f4), std::logic_error);
  fs::remove_all(dir);
}

TEST(FrameSet, AnInMemorySetHoldsWhatItIsGiven) {
  io::FrameSet set;
  EXPECT_TRUE(set.empty());
  EXPECT_EQ(set.reader(), nullptr);
  for (int k = 0; k < 3; ++k) set.push_back(std::make_shared<Frame>(test::history_frame(k)));
  EXPECT_FALSE(set.lazy());
  EXPECT_EQ(set.size(), 3u);
  EXPECT_EQ(set.resident(), 3u);
  EXPECT_DOUBLE_EQ(set.time(2), 1e-4);
  EXPECT_EQ(set.at(1)->cycle, 10);
  EXPECT_EQ(set.reads(), 0u);
}

TEST(FrameSet, ATruncatedFrameFileIsAnErrorWhenRead) {
  // VTK reads a truncated .vtu "successfully" with arrays missing; the reader must say so.
  const fs::path dir = write_run("truncated", 3);
  const std::string b = io::read_file(dir / "shell_0001.vtu");
  io::write_file_atomic(dir / "shell_0001.vtu", b.substr(0, b.size() / 3));
  const auto set = io::FrameSet::open(dir); // the index alone: fine
  EXPECT_NO_THROW((void)set.at(2));
  try {
    (void)set.at(1);
    ADD_FAILURE() << "no error for a truncated frame";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shell_0001.vtu"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("damaged VTK XML file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
