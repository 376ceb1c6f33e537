// Post-processing in the app: fixed fringe range, deformation scale and the history of an element
// or node, driven through the results panel's widgets on frames with known values.
#include "known_frames.hpp"
#include "render/colour_maps.hpp"
#include "studio/main_window.hpp"
#include "studio/plot_panel.hpp"
#include "studio/render_view.hpp"
#include "studio/results_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <cmath>
#include <gtest/gtest.h>

using namespace si::studio;

namespace {

using si::studio::test::kFrames;
using Post = si::studio::test::KnownFrames<false>;

/// Pixels left of the colour bar within 14 (of 255) of the damage map's top colour.
int top_colour_pixels(const QImage& im, int bar_x0) {
  const auto c = si::render::sequential_colour(1.0);
  int n = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < bar_x0; ++x) {
      const QRgb p = im.pixel(x, y);
      n += std::abs(qRed(p) - std::lround(255 * c[0])) <= 14 &&
           std::abs(qGreen(p) - std::lround(255 * c[1])) <= 14 &&
           std::abs(qBlue(p) - std::lround(255 * c[2])) <= 14;
    }
  return n;
}

} // namespace

TEST_F(Post, FixedRangeFromTheSpinBoxesSaturatesTheFringe) {
  RenderView* view = w->results()->view();
  child<QComboBox>("viewCombo")->setCurrentIndex(2); // back: faces seen head-on, exact colours
  // Last frame: damage_mean = 0.16 + 1e-4 e, all within 0.16..0.17, far below the top of 0..1.
  ASSERT_EQ(view->colour_range(), std::make_pair(0.0, 1.0));
  const int top_auto = top_colour_pixels(view->image(), view->colour_bar_box()[0]);
  auto* automatic = child<QCheckBox>("rangeAuto");
  auto* lo = child<QDoubleSpinBox>("rangeMin");
  auto* hi = child<QDoubleSpinBox>("rangeMax");
  automatic->setChecked(false);
  // Unticked, the boxes start at the range drawn.
  EXPECT_EQ(lo->value(), 0.0);
  EXPECT_EQ(hi->value(), 1.0);
  EXPECT_EQ(view->colour_range(), std::make_pair(0.0, 1.0));
  hi->setValue(0.1);
  EXPECT_EQ(view->colour_range(), std::make_pair(0.0, 0.1));
  ASSERT_EQ(w->results()->scene_options().range, std::make_pair(0.0, 0.1));
  const int top_fixed = top_colour_pixels(view->image(), view->colour_bar_box()[0]);
  std::printf("studio top-colour pixels: auto %d, 0..0.1 %d\n", top_auto, top_fixed);
  EXPECT_EQ(top_auto, 0);
  EXPECT_GT(top_fixed, 20000); // the whole plate (every value > 0.1) in the top colour
  // min >= max falls back to the automatic range; ticking auto restores it too.
  lo->setValue(0.2);
  EXPECT_FALSE(w->results()->scene_options().range.has_value());
  EXPECT_EQ(view->colour_range(), std::make_pair(0.0, 1.0));
  lo->setValue(0.0);
  automatic->setChecked(true);
  EXPECT_EQ(view->colour_range(), std::make_pair(0.0, 1.0));
}

TEST_F(Post, DeformationScaleScalesTheDrawnDent) {
  RenderView* view = w->results()->view();
  auto* scale = child<QDoubleSpinBox>("deformScale");
  auto z_extent = [&](double s) {
    scale->setValue(s);
    const auto b = view->shell_bounds();
    EXPECT_TRUE(b.has_value());
    return b ? (*b)[5] - (*b)[4] : -1.0;
  };
  // Last frame: the plate dented by 4 mm (less the Gaussian's tail at the edge).
  const double dz1 = z_extent(1.0);
  EXPECT_NEAR(dz1, 4e-3, 2e-5);
  EXPECT_LT(z_extent(0.0), 1e-15);
  EXPECT_NEAR(z_extent(2.0), 2 * dz1, 1e-12);
  EXPECT_NEAR(z_extent(25.0), 25 * dz1, 1e-12);
  EXPECT_EQ(w->results()->scene_options().deform_scale, 25.0);
}

TEST_F(Post, HistoryOfAnElementAndANodeInThePlotPanel) {
  auto* kind = child<QComboBox>("historyKind");
  auto* id = child<QSpinBox>("historyId");
  auto* plot = child<QPushButton>("historyPlot");
  EXPECT_EQ(id->maximum(), 99); // 10 x 10 elements
  id->setValue(17);
  plot->click();
  const QList<QPointF> e = w->plots()->series_data("element 17: damage_mean");
  ASSERT_EQ(e.size(), kFrames);
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_DOUBLE_EQ(e[k].x(), 5e-5 * k * 1e3);
    EXPECT_EQ(e[k].y(), si::test::history_damage(k, 17)) << "frame " << k;
  }
  // A pick sets the element; a node history of the z displacement at the plate centre.
  w->results()->set_history_target(si::io::Entity::element, 3);
  EXPECT_EQ(id->value(), 3);
  ASSERT_TRUE(w->results()->select_fringe("displacement", 2));
  kind->setCurrentIndex(1);
  EXPECT_EQ(id->maximum(), 120); // 11 x 11 nodes
  id->setValue(60);
  plot->click();
  const QList<QPointF> n = w->plots()->series_data("node 60: displacement_z");
  ASSERT_EQ(n.size(), kFrames);
  for (int k = 0; k < kFrames; ++k) EXPECT_NEAR(n[k].y(), -1e-3 * k, 1e-15);
  EXPECT_TRUE(w->plots()->series_data("element 17: damage_mean").isEmpty()); // replaced
  // A point field asked of an element: a message in the log, no new series.
  kind->setCurrentIndex(0);
  EXPECT_FALSE(w->results()->plot_history());
  EXPECT_NE(w->log_pane()->toPlainText().indexOf("no element (cell) field 'displacement'"), -1)
      << w->log_pane()->toPlainText().toStdString();
  EXPECT_EQ(w->plots()->series_data("node 60: displacement_z").size(), kFrames);
}
