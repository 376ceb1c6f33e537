#pragma once
// A window showing 5 synthetic frames with known values (si::test::history_frame), for the
// post-processing and pick-and-probe tests.
#include "../render/synthetic_frames.hpp"
#include "studio/main_window.hpp"
#include "studio/results_panel.hpp"

#include <QTest>
#include <gtest/gtest.h>
#include <memory>
#include <vector>

namespace si::studio::test {

constexpr int kFrames = 5;

/// `with_grid`: the frames also carry a small Euler grid holding a gelatin cylinder.
template <bool with_grid>
class KnownFrames : public ::testing::Test {
protected:
  void SetUp() override {
    w = std::make_unique<MainWindow>();
    w->resize(with_grid ? 1400 : 1280, with_grid ? 900 : 800);
    w->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    for (int k = 0; k < kFrames; ++k)
      frames.push_back(std::make_shared<si::Frame>(si::test::history_frame(k, with_grid)));
    w->results()->set_frames(frames, "known");
    ASSERT_TRUE(w->results()->select_fringe("damage_mean"));
  }
  template <class T>
  T* child(const char* name) {
    auto* c = w->results()->template findChild<T*>(name);
    EXPECT_NE(c, nullptr) << name;
    return c;
  }
  std::unique_ptr<MainWindow> w;
  std::vector<std::shared_ptr<const si::Frame>> frames;
};

} // namespace si::studio::test
