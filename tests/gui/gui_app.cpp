// The whole window, driven through its actions like a user would: open a case, run it to the
// end, read the view's pixels and the plots, cancel a run, reject a bad field, export, compare.
#include "../render/synthetic_frames.hpp"
#include "driver/checkpoint.hpp"
#include "io/case/file_util.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_reader.hpp"
#include "io/results/results_writer.hpp"
#include "render/colour_maps.hpp"
#include "render/renderer.hpp"
#include "studio/case_form.hpp"
#include "studio/main_window.hpp"
#include "studio/plot_panel.hpp"
#include "studio/render_view.hpp"
#include "studio/results_panel.hpp"
#include "studio/run_controller.hpp"
#include "studio/synthetic_run.hpp"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QProgressDialog>
#include <QTest>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace si::studio;

namespace {

const fs::path kCase = fs::path(SI_SOURCE_DIR) / "resources/cases/plate_154_coarse.toml";
// One folder per test: ctest runs the tests of this file in parallel processes, and runs that
// share a folder would overwrite each other's histories.
fs::path test_root() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::path(SI_BINARY_DIR) / "tests_gui" / "app" /
         (std::string(info->test_suite_name()) + "." + info->name());
}

// Fast synthetic run: 0.4 ms in 0.05 ms outputs = 8 intervals x 4 cycles, 9 frames, 33 rows.
constexpr int kCyclesPerOutput = 4;
RunFunction fast_run(int cycle_us = 300) {
  SyntheticRunOptions o;
  o.cycles_per_output = kCyclesPerOutput;
  o.cycle_wall = std::chrono::microseconds(cycle_us);
  return make_synthetic_run(o);
}

void set_text(MainWindow& w, const char* key, const QString& v) {
  auto* e = qobject_cast<QLineEdit*>(w.case_form()->field(key));
  ASSERT_NE(e, nullptr) << key;
  e->setText(v);
}

QAction* action(MainWindow& w, const char* name) {
  auto* a = w.findChild<QAction*>(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

int dist(QRgb p, const std::array<double, 3>& c) {
  return std::max({std::abs(qRed(p) - static_cast<int>(std::lround(255 * c[0]))),
                   std::abs(qGreen(p) - static_cast<int>(std::lround(255 * c[1]))),
                   std::abs(qBlue(p) - static_cast<int>(std::lround(255 * c[2])))});
}

/// Pixels outside `box` within `tol` of the damage map at some t in [t0, t1].
int damage_pixels(const QImage& im, std::array<int, 4> box, double t0, double t1, int tol = 14) {
  std::vector<std::array<double, 3>> map;
  for (int i = 0; i <= 128; ++i)
    map.push_back(si::render::sequential_colour(t0 + (t1 - t0) * i / 128));
  int n = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      if (x >= box[0] && x < box[2] && y >= box[1] && y < box[3]) continue;
      const QRgb p = im.pixel(x, y);
      for (const auto& c : map)
        if (dist(p, c) <= tol) {
          ++n;
          break;
        }
    }
  return n;
}

class App : public ::testing::Test {
protected:
  void SetUp() override {
    w = std::make_unique<MainWindow>();
    w->controller()->set_run_function(fast_run());
    w->set_runs_root(test_root());
    w->resize(1280, 800);
    w->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    ASSERT_TRUE(w->load_case(QString::fromStdString(kCase.string())));
    set_text(*w, "run.name", "app_run");
    // 0.4 ms, outputs every 0.05 ms: small enough for a test, several frames.
    w->case_form()->field("run.end_time_s")->setProperty("value", 0.4);
    w->case_form()->field("run.output_interval_s")->setProperty("value", 0.05);
  }
  bool run_to_end(int timeout_ms = 30000) {
    bool done = false;
    QObject::connect(w->controller(), &RunController::progress, w.get(),
                     [this] { progress_text = w->progress_label()->text(); });
    QObject::connect(w.get(), &MainWindow::run_done, w.get(), [&](bool, bool) { done = true; });
    action(*w, "actionRun")->trigger();
    return QTest::qWaitFor([&] { return done; }, timeout_ms);
  }
  std::unique_ptr<MainWindow> w;
  QString progress_text; ///< the status bar during the run
};

} // namespace

TEST_F(App, RunsACaseToTheEndAndShowsDamageColours) {
  EXPECT_EQ(w->recent_files().value(0), QString::fromStdString(fs::absolute(kCase).string()));
  auto* recent = w->findChild<QMenu*>("menuRecent");
  ASSERT_NE(recent, nullptr);
  ASSERT_FALSE(recent->actions().isEmpty());
  EXPECT_TRUE(recent->actions().first()->text().contains("plate_154_coarse.toml"));
  ASSERT_TRUE(run_to_end());
  EXPECT_TRUE(w->run_finished());
  EXPECT_EQ(w->progress_bar()->value(), 1000);
  EXPECT_EQ(w->results()->frame_count(), 9);
  EXPECT_TRUE(action(*w, "actionRun")->isEnabled());
  EXPECT_FALSE(action(*w, "actionCancel")->isEnabled());
  EXPECT_TRUE(progress_text.contains("cycles/s")) << progress_text.toStdString();
  EXPECT_TRUE(progress_text.contains("ETA")) << progress_text.toStdString();
  EXPECT_TRUE(w->progress_label()->text().contains("finished"));

  // Plots: one point per history row (t = 0 and 8 x 4 cycles).
  const QStringList names = w->plots()->series_names();
  EXPECT_TRUE(names.contains("contact_force_N"));
  EXPECT_TRUE(names.contains("boundary_reaction_N"));
  EXPECT_TRUE(names.contains("kinetic_energy_J"));
  for (const auto& n : names) EXPECT_EQ(w->plots()->series_points(n), 33) << n.toStdString();
  EXPECT_NEAR(w->plots()->cursor_time(), 0.4e-3, 1e-12) << "cursor follows the last frame";

  // The view, head-on and without the gelatin, shows the damage map on the plate.
  auto* panel = w->results();
  ASSERT_TRUE(panel->select_fringe("damage_mean"));
  panel->findChild<QComboBox*>("viewCombo")->setCurrentIndex(1); // front
  panel->findChild<QWidget*>("showGelatin")->setProperty("checked", false);
  const QImage im = panel->view()->image();
  ASSERT_FALSE(im.isNull());
  const auto box = panel->view()->colour_bar_box();
  const int total = im.width() * im.height();
  const int low = damage_pixels(im, box, 0.0, 0.2), high = damage_pixels(im, box, 0.6, 1.0);
  EXPECT_GT(low + high, total / 20) << "damage-coloured pixels: " << low + high << " of " << total;
  EXPECT_GT(high, total / 200) << "damaged zone visible";
  EXPECT_GT(low, total / 200) << "undamaged plate visible";

  // A click picks the element under the cursor; the status bar shows its value.
  auto* view = panel->view();
  // The centre elements are eroded (hidden) at the end: try points along the middle row.
  QPoint centre;
  std::optional<int> picked;
  for (int k = 3; k <= 7 && !picked; ++k) {
    centre = QPoint(view->width() * k / 10, view->height() / 2);
    picked = view->pick(centre.x(), centre.y());
  }
  ASSERT_TRUE(picked.has_value()) << "the plate fills the middle of the front view";
  QTest::mouseClick(view, Qt::LeftButton, {}, centre);
  const QString pick_text = w->findChild<QLabel*>("pickLabel")->text();
  EXPECT_TRUE(pick_text.startsWith(QString("element %1: damage_mean = ").arg(*picked)))
      << pick_text.toStdString();

  // Time slider moves the cursor and the picture.
  panel->set_current_index(0);
  EXPECT_NEAR(w->plots()->cursor_time(), 0.0, 1e-15);
  EXPECT_LT(damage_pixels(panel->view()->image(), box, 0.6, 1.0), high / 4) << "no damage at t = 0";
}

TEST_F(App, CancelReturnsControlAndLeavesAReadableFolder) {
  // 4 ms = 80 outputs x 4 cycles x 20 ms: 6.4 s if not cancelled, so the cancel lands mid-run
  // even when the first render (VTK start-up) holds the event loop for a second or two.
  w->controller()->set_run_function(fast_run(20000));
  w->case_form()->field("run.end_time_s")->setProperty("value", 4.0);
  ASSERT_TRUE(w->preview_case()); // warms the renderer up
  bool done = false, cancelled = false;
  QObject::connect(w.get(), &MainWindow::run_done, w.get(), [&](bool, bool c) {
    done = true;
    cancelled = c;
  });
  action(*w, "actionRun")->trigger();
  EXPECT_TRUE(action(*w, "actionCancel")->isEnabled());
  int arrived = 0;
  QObject::connect(w->controller(), &RunController::frame, w.get(), [&] { ++arrived; });
  ASSERT_TRUE(QTest::qWaitFor([&] { return arrived >= 2; }, 10000));
  // Pause holds the solver (no frames), Resume lets it go on.
  auto* pause = action(*w, "actionPause");
  pause->trigger();
  EXPECT_EQ(pause->text(), "Resume");
  QTest::qWait(200);
  const int held = arrived;
  QTest::qWait(400); // 5 output intervals of this run
  EXPECT_EQ(arrived, held) << "no frames while paused";
  pause->trigger();
  EXPECT_EQ(pause->text(), "Pause");
  EXPECT_TRUE(QTest::qWaitFor([&] { return arrived > held; }, 5000)) << "resumed";
  QElapsedTimer clock;
  clock.start();
  action(*w, "actionCancel")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return done; }, 5000));
  std::printf("synthetic run: cancel returned control in %lld ms\n",
              static_cast<long long>(clock.elapsed()));
  EXPECT_LT(clock.elapsed(), 500) << "one output interval is 4 cycles = 80 ms here";
  EXPECT_TRUE(cancelled);
  EXPECT_TRUE(action(*w, "actionRun")->isEnabled());
  const int frames = w->results()->frame_count();
  EXPECT_LT(frames, 81);
  const fs::path dir = w->current_run_dir();
  ASSERT_TRUE(w->open_result(QString::fromStdString(dir.string())));
  EXPECT_EQ(w->results()->frame_count(), frames);
  EXPECT_GT(w->plots()->series_points("contact_force_N"), 1);
}

TEST_F(App, ABadFieldIsRejectedWithAMessage) {
  set_text(*w, "target.layer_angles_deg", "0, 45, x");
  action(*w, "actionRun")->trigger();
  EXPECT_FALSE(w->controller()->running());
  EXPECT_TRUE(w->form_message()->text().contains("target.layer_angles_deg"))
      << w->form_message()->text().toStdString();
  // Editing clears the message; a valid form runs.
  set_text(*w, "target.layer_angles_deg", "0 0 0 0 0 0");
  w->case_form()->edited();
  EXPECT_TRUE(w->form_message()->text().isEmpty());
}

TEST_F(App, ExportsTheRenderersImageAndThePlottedSeries) {
  ASSERT_TRUE(run_to_end());
  fs::create_directories(test_root());
  const QString png = QString::fromStdString((test_root() / "export.png").string());
  const QString csv = QString::fromStdString((test_root() / "export.csv").string());
  ASSERT_TRUE(w->export_png(png, 400, 300));
  ASSERT_TRUE(w->export_csv(csv));
  // The PNG is exactly what si_render draws for that frame and those options.
  si::render::OffscreenRenderer r(400, 300);
  r.set_frame(*w->results()->view()->frame(), w->results()->view()->options());
  r.reset_camera();
  const auto ref = r.render();
  const QImage got = QImage(png).convertToFormat(QImage::Format_RGBA8888);
  ASSERT_EQ(got.width(), 400);
  ASSERT_EQ(got.height(), 300);
  int differ = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x) {
      const auto* a = got.constScanLine(y) + 4 * x;
      const auto* b = ref.rgba.data() + 4 * (static_cast<std::size_t>(y) * 400 + x);
      differ += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 3;
    }
  EXPECT_EQ(differ, 0);
  // Play runs through the frames to the last one and stops.
  w->results()->set_current_index(0);
  auto* play = w->results()->findChild<QAbstractButton*>("playButton");
  ASSERT_NE(play, nullptr);
  play->click();
  EXPECT_TRUE(QTest::qWaitFor([&] { return !play->isChecked(); }, 10000));
  EXPECT_EQ(w->results()->current_index(), 8);
  std::ifstream in(csv.toStdString());
  std::string header, line;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line)) rows += !line.empty();
  EXPECT_EQ(rows, 33);
  EXPECT_NE(header.find("contact_force_N [N]"), std::string::npos) << header;
}

TEST_F(App, MouseRotatesAndComparesTwoRunsSideBySide) {
  ASSERT_TRUE(run_to_end());
  const fs::path first = w->current_run_dir();
  auto* view = w->results()->view();
  const QImage before = view->image();
  QTest::mousePress(view, Qt::LeftButton, {}, QPoint(100, 100));
  QTest::mouseMove(view, QPoint(180, 120));
  QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(180, 120));
  EXPECT_NE(view->image(), before) << "a drag rotates the camera";
  const QImage rotated = view->image();
  QWheelEvent wheel(QPointF(100, 100), view->mapToGlobal(QPointF(100, 100)), QPoint(),
                    QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  EXPECT_NE(view->image(), rotated) << "the wheel zooms";
  // The view renders at its own size (device pixels) after a resize.
  w->resize(1000, 700);
  QTest::qWait(50);
  const double dpr = view->devicePixelRatioF();
  EXPECT_EQ(view->image().width(), static_cast<int>(std::lround(view->width() * dpr)));
  EXPECT_EQ(view->image().height(), static_cast<int>(std::lround(view->height() * dpr)));

  // Second run at another speed, then compare with the first.
  w->case_form()->field("projectile.velocity_m_s")->setProperty("value", 200.0);
  set_text(*w, "run.name", "app_run_200");
  ASSERT_TRUE(run_to_end());
  ASSERT_TRUE(w->compare_with(QString::fromStdString(first.string())));
  EXPECT_TRUE(w->results()->comparing());
  EXPECT_TRUE(w->results()->compare_view()->isVisible());
  EXPECT_FALSE(w->results()->compare_view()->image().isNull());
  EXPECT_EQ(w->plots()->series_points("app_run_200: contact_force_N"), 33);
  EXPECT_EQ(w->plots()->series_points("app_run: contact_force_N"), 33);
}

TEST_F(App, PreviewShowsTheMeshedTargetBeforeRunning) {
  ASSERT_TRUE(w->preview_case());
  EXPECT_EQ(w->results()->frame_count(), 1);
  const auto f = w->results()->view()->frame();
  ASSERT_TRUE(f && f->shell);
  EXPECT_EQ(f->shell->quads.size(), 400u); // plate_154_coarse: 20 x 20 quads
  EXPECT_FALSE(w->results()->view()->image().isNull());
}

// The real solver (si::driver::run_case) on the shipped coarse rigid-plate case: ~4 s of run.
class SolverApp : public App {
protected:
  void SetUp() override {
    w = std::make_unique<MainWindow>();
    w->set_runs_root(test_root());
    w->resize(1280, 800);
    w->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    ASSERT_TRUE(w->load_case(QString::fromStdString(kRigid.string())));
  }
  const fs::path kRigid = fs::path(SI_SOURCE_DIR) / "resources/cases/wilbeck_117_coarse.toml";
};

/// Pixels where red clearly exceeds green: the pink gelatin (the background is grey-blue).
int gelatin_pixels(const QImage& im) {
  int n = 0;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) n += qRed(im.pixel(x, y)) - qGreen(im.pixel(x, y)) > 40;
  return n;
}

TEST_F(SolverApp, RunsTheCoarseRigidPlateCaseToTheEnd) {
  ASSERT_TRUE(run_to_end(120000));
  EXPECT_TRUE(w->run_finished());
  // end 1.303 ms, outputs every 0.2171 ms: t = 0 and 6 outputs.
  EXPECT_EQ(w->results()->frame_count(), 7);
  // The last frame lies within one output interval of the end (the driver decides the exact
  // output times, e.g. a clock that starts at the nose contact).
  EXPECT_GT(w->results()->current_time(), 1.303e-3 - 2.171e-4);
  EXPECT_LE(w->results()->current_time(), 1.303e-3 + 1e-9);
  const auto h = si::io::read_history_csv(w->current_run_dir() / "histories.csv");
  EXPECT_GT(h.rows(), 10u);
  EXPECT_EQ(w->plots()->series_points("wall_force"), static_cast<int>(h.rows()));
  EXPECT_EQ(w->plots()->series_points("energy_kinetic"), static_cast<int>(h.rows()));
  const QImage im = w->results()->view()->image();
  const int total = im.width() * im.height();
  EXPECT_GT(gelatin_pixels(im), total / 50) << "the 0.5 gelatin surface is drawn";
  w->results()->findChild<QWidget*>("showGelatin")->setProperty("checked", false);
  EXPECT_LT(gelatin_pixels(w->results()->view()->image()), total / 1000);
}

TEST_F(SolverApp, CancelStopsTheSolverAndKeepsAReadableFolder) {
  bool done = false, cancelled = false;
  QObject::connect(w.get(), &MainWindow::run_done, w.get(), [&](bool, bool c) {
    done = true;
    cancelled = c;
  });
  // Four times the case's end time (24 outputs, ~10 s of run), so the cancel lands mid-run; frames
  // written to disk (the shipped case writes none).
  w->case_form()->field("run.end_time_s")->setProperty("value", 5.212);
  ASSERT_TRUE(w->preview_case()); // warms the renderer up
  w->case_form()->field("output.frames")->setProperty("checked", true);
  int arrived = 0;
  QObject::connect(w->controller(), &RunController::frame, w.get(), [&] { ++arrived; });
  action(*w, "actionRun")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return arrived >= 2 || done; }, 60000));
  ASSERT_FALSE(done) << "the run ended before it could be cancelled";
  QElapsedTimer clock;
  clock.start();
  action(*w, "actionCancel")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return done; }, 10000));
  // One output interval of this case takes about 0.6 s of wall time on two cores.
  std::printf("solver run: cancel returned control in %lld ms after %d frames\n",
              static_cast<long long>(clock.elapsed()), arrived);
  EXPECT_LT(clock.elapsed(), 2000);
  EXPECT_TRUE(cancelled);
  const int frames = w->results()->frame_count();
  EXPECT_LT(frames, 25);
  ASSERT_TRUE(w->open_result(QString::fromStdString(w->current_run_dir().string())));
  EXPECT_EQ(w->results()->frame_count(), frames);
  EXPECT_GT(w->plots()->series_points("wall_force"), 1);
  // Cancel keeps a checkpoint of the state it stopped at, sound and of this folder's case.
  const fs::path ck = w->current_run_dir() / si::driver::kCheckpointFile;
  ASSERT_TRUE(fs::exists(ck));
  EXPECT_NO_THROW(si::io::CheckpointReader{ck});
}

TEST_F(SolverApp, CoupledPlateRunShowsTheShellInDamageColours) {
  // The coupled solver (run_coupled_case) on plate_154_coarse, first 0.025 ms: 3 frames.
  ASSERT_TRUE(w->load_case(QString::fromStdString(
      (fs::path(SI_SOURCE_DIR) / "resources/cases/plate_154_coarse.toml").string())));
  w->case_form()->field("run.end_time_s")->setProperty("value", 0.025);
  w->case_form()->field("run.output_interval_s")->setProperty("value", 0.0125);
  ASSERT_TRUE(run_to_end(120000));
  ASSERT_EQ(w->results()->frame_count(), 3);
  const auto f = w->results()->view()->frame();
  ASSERT_TRUE(f && f->shell);
  EXPECT_EQ(f->shell->quads.size(), 400u);
  auto* panel = w->results();
  ASSERT_TRUE(panel->select_fringe("damage_mean"));
  panel->findChild<QComboBox*>("viewCombo")->setCurrentIndex(1); // front
  panel->findChild<QWidget*>("showGelatin")->setProperty("checked", false);
  const QImage im = panel->view()->image();
  const int total = im.width() * im.height();
  EXPECT_GT(damage_pixels(im, panel->view()->colour_bar_box(), 0.0, 1.0), total / 20);
  EXPECT_GT(w->plots()->series_points("contact_force"), 3);
}

TEST_F(App, ADamagedResultFolderIsAnErrorInTheLogNotACrash) {
  // A sound folder of two synthetic frames, then three ways of breaking a copy of it.
  const fs::path base = fs::path(SI_BINARY_DIR) / "test_tmp" / "gui_damaged";
  fs::remove_all(base);
  const fs::path good = base / "good";
  {
    si::io::ResultWriter wr(good);
    wr.write_frame(si::test::synthetic_frame(0.0));
    wr.write_frame(si::test::synthetic_frame(2.5e-4));
  }
  ASSERT_TRUE(w->open_result(QString::fromStdString(good.string())));
  ASSERT_EQ(w->results()->frame_count(), 2);
  const auto broken = [&](const std::string& name, const std::function<void(const fs::path&)>& f) {
    const fs::path d = base / name;
    fs::copy(good, d, fs::copy_options::recursive);
    f(d);
    return d;
  };
  const std::vector<fs::path> bad = {
      broken("garbage_pvd",
             [](const fs::path& d) { si::io::write_file_atomic(d / "results.pvd", "<VTK"); }),
      broken("missing_frame", [](const fs::path& d) { fs::remove(d / "shell_0001.vtu"); }),
      broken("truncated_frame",
             [](const fs::path& d) {
               const std::string b = si::io::read_file(d / "shell_0001.vtu");
               si::io::write_file_atomic(d / "shell_0001.vtu", b.substr(0, b.size() / 3));
             }),
  };
  for (const fs::path& d : bad) {
    SCOPED_TRACE(d.filename().string());
    w->log_pane()->clear();
    EXPECT_FALSE(w->open_result(QString::fromStdString(d.string())));
    EXPECT_FALSE(w->log_pane()->toPlainText().isEmpty()) << "the error is in the log";
    EXPECT_EQ(w->results()->frame_count(), 2) << "the results shown before stay";
  }
  // The window still works.
  EXPECT_TRUE(w->open_result(QString::fromStdString(good.string())));
}

TEST_F(SolverApp, ClosingTheWindowDuringARunCancelsItAndLeavesAReadableFolder) {
  w->case_form()->field("run.end_time_s")->setProperty("value", 5.212); // ~10 s of run
  w->case_form()->field("output.frames")->setProperty("checked", true);
  int arrived = 0;
  QObject::connect(w->controller(), &RunController::frame, w.get(), [&] { ++arrived; });
  action(*w, "actionRun")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return arrived >= 2; }, 60000));
  const fs::path dir = w->current_run_dir();
  QElapsedTimer clock;
  clock.start();
  w->close();
  w.reset(); // the controller cancels and joins the solver
  std::printf("closed during a run: the window went in %lld ms\n",
              static_cast<long long>(clock.elapsed()));
  EXPECT_LT(clock.elapsed(), 5000);
  const si::io::ResultReader reader(dir);
  EXPECT_GE(reader.frames().size(), 2u);
  for (std::size_t i = 0; i < reader.frames().size(); ++i) EXPECT_NO_THROW(reader.load(i)) << i;
  EXPECT_TRUE(fs::exists(dir / "histories.csv"));
  EXPECT_TRUE(fs::exists(dir / si::driver::kCheckpointFile));
  w = std::make_unique<MainWindow>(); // for the fixture's tear-down
}

// Export animation: every frame held into a movie with a progress dialog that runs to its end;
// ffprobe decodes the movie's 9 frames, and the first and last differ (the damage grows).
TEST_F(App, ExportsAnAnimationOfEveryFrameWithAProgressDialog) {
  ASSERT_TRUE(run_to_end());
  ASSERT_EQ(w->results()->frame_count(), 9);
  ASSERT_NE(action(*w, "actionExportAnimation"), nullptr);
  fs::create_directories(test_root());
  for (const char* ext : {".ogv", ".gif"}) {
    const fs::path movie = test_root() / (std::string("impact") + ext);
    ASSERT_TRUE(w->export_animation(QString::fromStdString(movie.string()), 320, 240))
        << w->log_pane()->toPlainText().toStdString();
    auto* progress = w->findChild<QProgressDialog*>("animationProgress");
    ASSERT_NE(progress, nullptr);
    EXPECT_EQ(progress->maximum(), 18) << "a range pass and a render pass over 9 frames";
    EXPECT_EQ(progress->value(), 18);
    const fs::path probe = test_root() / "probe.txt";
    const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=width,height,nb_read_frames -of csv=p=0 '" +
                            movie.string() + "' > '" + probe.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "ffprobe (Debian package ffmpeg) on " << movie;
    std::ifstream in(probe);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "320,240,9") << ext;
    std::vector<std::string> md5;
    const fs::path sums = test_root() / "md5.txt";
    const std::string md5_cmd = "ffmpeg -v error -y -i '" + movie.string() +
                                "' -f framemd5 -pix_fmt rgb24 '" + sums.string() + "'";
    ASSERT_EQ(std::system(md5_cmd.c_str()), 0);
    std::ifstream s(sums);
    while (std::getline(s, line))
      if (!line.empty() && line[0] != '#') md5.push_back(line.substr(line.rfind(',') + 1));
    ASSERT_EQ(md5.size(), 9u) << ext;
    std::sort(md5.begin(), md5.end());
    EXPECT_EQ(std::unique(md5.begin(), md5.end()) - md5.begin(), 9) << ext << ": frames repeat";
  }
  EXPECT_FALSE(w->export_animation(QString::fromStdString((test_root() / "m.avi").string())));
  EXPECT_NE(w->log_pane()->toPlainText().indexOf(".ogv, .mp4 or .gif"), -1);
}
