// Lazy frames in the window: opening a result folder reads its index and the frame shown only;
// each frame is read when first shown and the cache keeps a few; the history of an element is
// taken from the shell files and matches what was written.
#include "../render/synthetic_frames.hpp"
#include "io/results/results_writer.hpp"
#include "studio/main_window.hpp"
#include "studio/plot_panel.hpp"
#include "studio/render_view.hpp"
#include "studio/results_panel.hpp"

#include <QComboBox>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <filesystem>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace si::studio;

TEST(Lazy, OpeningAFolderReadsOnlyTheFrameItShows) {
  const fs::path dir = fs::path(SI_BINARY_DIR) / "tests_gui" / "lazy_run";
  fs::remove_all(dir);
  constexpr int kFrames = 8;
  {
    si::io::ResultWriter writer(dir);
    for (int k = 0; k < kFrames; ++k) writer.write_frame(si::test::history_frame(k, true));
  }
  MainWindow w;
  w.resize(1280, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_result(QString::fromStdString(dir.string())));
  const auto& frames = w.results()->frames();
  ASSERT_TRUE(frames.lazy());
  EXPECT_EQ(w.results()->frame_count(), kFrames);
  EXPECT_EQ(frames.reads(), 1u); // the last frame, shown; the others only by their times
  EXPECT_EQ(frames.resident(), 1u);
  EXPECT_DOUBLE_EQ(w.results()->current_time(), 5e-5 * (kFrames - 1));
  auto* slider = w.results()->findChild<QSlider*>("timeSlider");
  slider->setValue(0);
  EXPECT_EQ(frames.reads(), 2u);
  slider->setValue(kFrames - 1); // still cached
  EXPECT_EQ(frames.reads(), 2u);
  for (int k = 0; k < kFrames; ++k) slider->setValue(k); // the cache keeps 4 at most
  EXPECT_LE(frames.resident(), 4u);
  EXPECT_EQ(w.results()->view()->frame()->time, 5e-5 * (kFrames - 1));
  // The history of element 21 over every frame, from the files: the values written.
  const std::size_t reads = frames.reads();
  w.results()->findChild<QSpinBox*>("historyId")->setValue(21);
  w.results()->findChild<QPushButton*>("historyPlot")->click();
  const QList<QPointF> h = w.plots()->series_data("element 21: damage_mean");
  ASSERT_EQ(h.size(), kFrames);
  for (int k = 0; k < kFrames; ++k) EXPECT_EQ(h[k].y(), si::test::history_damage(k, 21));
  EXPECT_EQ(frames.reads(), reads); // not through the frame cache: no grid file was read
}
