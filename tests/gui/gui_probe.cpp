// Pick and probe in the 3-D view, on frames with known values: a click on an element (found by
// its screen position) or near a node plots that history of the current fringe, a typed or
// drawn probe line plots a grid field along it, and a clip plane cuts one side away.
#include "known_frames.hpp"
#include "studio/main_window.hpp"
#include "studio/plot_panel.hpp"
#include "studio/render_view.hpp"
#include "studio/results_panel.hpp"

#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <cmath>
#include <gtest/gtest.h>

using namespace si::studio;

namespace {

using si::studio::test::kFrames;

class Probe : public si::studio::test::KnownFrames<true> {
protected:
  RenderView* view() { return w->results()->view(); }
  /// Centroid of element `e` of the frame shown (the last), m.
  std::array<double, 3> centroid(int e) const {
    const auto& s = *frames.back()->shell;
    std::array<double, 3> c{};
    for (int n : s.quads[static_cast<std::size_t>(e)]) {
      c[0] += 0.25 * s.x[static_cast<std::size_t>(n)];
      c[1] += 0.25 * s.y[static_cast<std::size_t>(n)];
      c[2] += 0.25 * s.z[static_cast<std::size_t>(n)];
    }
    return c;
  }
};

/// Pixels that differ between two images of the same size, left and right of column `cx`
/// (a 3-pixel band around it not counted).
std::pair<int, int> changed_sides(const QImage& a, const QImage& b, int cx) {
  int left = 0, right = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) {
        if (x < cx - 3) ++left;
        if (x > cx + 3) ++right;
      }
  return {left, right};
}

int magenta_pixels(const QImage& im) {
  int n = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      const QRgb p = im.pixel(x, y);
      n += qRed(p) > 180 && qGreen(p) < 60 && qBlue(p) > 100 && qBlue(p) < 180;
    }
  return n;
}

} // namespace

TEST_F(Probe, AClickOnAnElementOrNearANodePlotsItsHistoryOfTheFringe) {
  child<QComboBox>("viewCombo")->setCurrentIndex(1); // front
  const int e = 37;
  const QPointF at = view()->project(centroid(e));
  QTest::mouseClick(view(), Qt::LeftButton, {}, at.toPoint());
  const QList<QPointF> h = w->plots()->series_data("element 37: damage_mean");
  ASSERT_EQ(h.size(), kFrames) << w->plots()->series_names().join(", ").toStdString();
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_DOUBLE_EQ(h[k].x(), frames[static_cast<std::size_t>(k)]->time * 1e3);
    EXPECT_EQ(h[k].y(), frames[static_cast<std::size_t>(k)]->shell->cell_fields[0].values[e]);
  }
  EXPECT_TRUE(w->findChild<QLabel*>("pickLabel")->text().startsWith("element 37"));
  EXPECT_TRUE(w->plots()->chart_names().contains("chartHistory"));

  // A point field: the click goes to the nearest node. Node 60 is the plate's centre; click a
  // quarter of the way from it toward the centre of element 55 (one of its four).
  ASSERT_TRUE(w->results()->select_fringe("displacement", 2));
  const auto& s = *frames.back()->shell;
  const std::array<double, 3> n60{s.x[60], s.y[60], s.z[60]};
  const auto c55 = centroid(55);
  std::array<double, 3> near{};
  for (int d = 0; d < 3; ++d)
    near[static_cast<std::size_t>(d)] =
        0.75 * n60[static_cast<std::size_t>(d)] + 0.25 * c55[static_cast<std::size_t>(d)];
  QTest::mouseClick(view(), Qt::LeftButton, {}, view()->project(near).toPoint());
  const QList<QPointF> n = w->plots()->series_data("node 60: displacement_z");
  ASSERT_EQ(n.size(), kFrames) << w->plots()->series_names().join(", ").toStdString();
  for (int k = 0; k < kFrames; ++k)
    EXPECT_EQ(n[k].y(),
              frames[static_cast<std::size_t>(k)]->shell->point_fields[0].values[3 * 60 + 2]);
  EXPECT_EQ(n[4].y(), -4e-3); // the 4 mm dent of the last frame at the centre
  EXPECT_EQ(child<QComboBox>("historyKind")->currentIndex(), 1);
}

TEST_F(Probe, ATypedLineProbePlotsTheGridFieldAlongItAndIsDrawn) {
  child<QComboBox>("viewCombo")->setCurrentIndex(0);
  child<QCheckBox>("showGelatin")->setChecked(false); // the line runs through it
  const int before = magenta_pixels(view()->image());
  // The grid: 6 x 6 x 8 cells of 20 mm from (-60, -60, -50) mm; a line down through x = y = 10.
  child<QLineEdit>("lineFrom")->setText("10, 10, 110");
  child<QLineEdit>("lineTo")->setText("10, 10, -50");
  auto* field = child<QComboBox>("lineField");
  field->setCurrentIndex(field->findText("pressure"));
  ASSERT_GE(field->currentIndex(), 0);
  child<QPushButton>("linePlot")->click();
  const QList<QPointF> pts = w->plots()->series_data("line: pressure");
  ASSERT_GE(pts.size(), 198);
  const auto& g = *frames.back()->grid;
  const auto& p = g.cell_fields[3]; // pressure
  ASSERT_EQ(p.name, "pressure");
  int checked = 0;
  for (const auto& pt : pts) {
    const double z = 0.110 - pt.x() * 1e-3; // arc in mm from the top
    const double kz = (z - g.origin[2]) / g.spacing[2];
    if (std::abs(kz - std::round(kz)) < 1e-6) continue; // on a cell face: either side
    const int k = std::clamp(static_cast<int>(std::floor(kz)), 0, g.cells[2] - 1);
    const int i = 3, j = 3; // x = y = 10 mm
    EXPECT_EQ(pt.y(), p.values[static_cast<std::size_t>((k * g.cells[1] + j) * g.cells[0] + i)])
        << "z = " << z;
    ++checked;
  }
  EXPECT_GT(checked, 190);
  EXPECT_TRUE(w->plots()->chart_names().contains("chartLine"));
  EXPECT_EQ(w->plots()->axis("chartLine", true).scale.unit, "mm");
  // Drawn over the scene in magenta, and the profile follows the frame shown.
  EXPECT_EQ(before, 0);
  EXPECT_GT(magenta_pixels(view()->image()), 60);
  child<QSlider>("timeSlider")->setValue(0);
  bool named = false;
  for (auto* s : w->plots()->chart("chartLine")->series())
    named |= s->objectName() == "line: pressure" && s->name().contains("t = 0.000 ms");
  EXPECT_TRUE(named);
  // Bad ends are reported, not plotted.
  child<QLineEdit>("lineTo")->setText("10, 10");
  child<QPushButton>("linePlot")->click();
  EXPECT_TRUE(w->findChild<QWidget*>("logPane")
                  ->property("plainText")
                  .toString()
                  .contains("the line's ends are 'x, y, z' in mm"));
}

TEST_F(Probe, ALineDrawnOnTheSectionViewLiesOnTheCutPlane) {
  child<QComboBox>("viewCombo")->setCurrentIndex(3); // section: the cut plane y = 0
  child<QToolButton>("lineDraw")->setChecked(true);
  // From the top of the grid to near its bottom, a little off the axis (in the grid).
  const QPoint a = view()->project({0.01, 0, 0.10}).toPoint();
  const QPoint b = view()->project({0.03, 0, -0.04}).toPoint();
  ASSERT_GT((b - a).manhattanLength(), 20);
  const QPointF origin = view()->project({0, 0, 0});
  QTest::mousePress(view(), Qt::LeftButton, {}, a);
  QTest::mouseMove(view(), (a + b) / 2);
  QTest::mouseMove(view(), b);
  QTest::mouseRelease(view(), Qt::LeftButton, {}, b);
  const auto line = w->results()->line();
  ASSERT_TRUE(line.has_value());
  for (const auto& p : *line) EXPECT_NEAR(p[1], 0.0, 1e-9);
  // The ends are where the pointer was.
  const QPointF pa = view()->project((*line)[0]), pb = view()->project((*line)[1]);
  EXPECT_NEAR(pa.x(), a.x(), 1.5);
  EXPECT_NEAR(pa.y(), a.y(), 1.5);
  EXPECT_NEAR(pb.x(), b.x(), 1.5);
  EXPECT_NEAR(pb.y(), b.y(), 1.5);
  EXPECT_FALSE(w->plots()->series_data("line: pressure").isEmpty());
  // In line mode a drag does not turn the view.
  EXPECT_EQ(view()->project({0, 0, 0}), origin);
}

TEST_F(Probe, AClipPlaneCutsAwayTheSideBehindItsNormal) {
  child<QComboBox>("viewCombo")->setCurrentIndex(1); // front: +x to the right
  child<QCheckBox>("showGelatin")->setChecked(false);
  const QImage whole = view()->image();
  const int cx = static_cast<int>(std::lround(view()->project({0, 0, 0}).x()));
  child<QComboBox>("clipAxis")->setCurrentIndex(0);
  child<QDoubleSpinBox>("clipPosition")->setValue(0.0);
  child<QCheckBox>("clipOn")->setChecked(true);
  ASSERT_TRUE(w->results()->scene_options().clip.has_value());
  const auto [left, right] = changed_sides(whole, view()->image(), cx);
  std::printf("clip x >= 0: %d pixels changed left of x = 0, %d right\n", left, right);
  EXPECT_GT(left, 20000); // the half plate x < 0 is gone
  EXPECT_LT(right, 100);  // FXAA touches a few pixels past the cut (14 measured)
  child<QCheckBox>("clipFlip")->setChecked(true);
  const auto [left2, right2] = changed_sides(whole, view()->image(), cx);
  EXPECT_LT(left2, 100);
  EXPECT_GT(right2, 20000);
  // Moved to x = 100 mm (flipped: x <= 100 mm stays): the cut moves right.
  child<QDoubleSpinBox>("clipPosition")->setValue(100.0);
  const int cx100 = static_cast<int>(std::lround(view()->project({0.1, 0, 0}).x()));
  const auto [left3, right3] = changed_sides(whole, view()->image(), cx100);
  EXPECT_LT(left3, 100);
  EXPECT_GT(right3, 10000);
  EXPECT_LT(right3, right2);
}
