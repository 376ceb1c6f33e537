// The worker: a run in a QThread reports progress and frames through queued signals, pauses,
// cancels promptly and leaves a readable histories.csv; the case form rejects bad input.
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "io/case/case_keys.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_reader.hpp"
#include "studio/case_form.hpp"
#include "studio/case_io.hpp"
#include "studio/case_preview.hpp"
#include "studio/results_panel.hpp"
#include "studio/run_controller.hpp"
#include "studio/synthetic_run.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QTest>
#include <QThread>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

namespace fs = std::filesystem;
using namespace si::studio;

namespace {

si::Case small_case() {
  si::Case c = default_case(); // materials resolved, as a loaded case file
  c.name = "gui_small";
  c.run.end_time_s = 1.0e-3;
  c.run.output_interval_s = 1.0e-4;
  c.target.elements_per_side = 8;
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SI_BINARY_DIR) / "tests_gui" / name;
  fs::remove_all(d);
  return d;
}

struct Recorder : QObject {
  int frames = 0, progress = 0, warnings = 0;
  bool done = false, ok = false, cancelled = false;
  Qt::HANDLE frame_thread = nullptr;
  void attach(RunController& rc) {
    connect(&rc, &RunController::frame, this, [this](std::shared_ptr<const si::Frame> f) {
      ASSERT_TRUE(f);
      ++frames;
      frame_thread = QThread::currentThreadId();
    });
    connect(&rc, &RunController::progress, this, [this](si::Progress) { ++progress; });
    connect(&rc, &RunController::log, this, [this](int level, QString) {
      if (level == static_cast<int>(si::LogLevel::warning)) ++warnings;
    });
    connect(&rc, &RunController::finished, this, [this](bool o, bool c, QString) {
      done = true;
      ok = o;
      cancelled = c;
    });
  }
};

} // namespace

TEST(Worker, RunsToTheEndWithFramesOnTheGuiThread) {
  RunController rc;
  SyntheticRunOptions opt;
  opt.cycles_per_output = 5;
  opt.cycle_wall = std::chrono::microseconds(200);
  rc.set_run_function(make_synthetic_run(opt));
  Recorder rec;
  rec.attach(rc);
  const auto dir = fresh_dir("worker_full");
  ASSERT_TRUE(rc.start(small_case(), dir));
  EXPECT_FALSE(rc.start(small_case(), dir)) << "a second run must be refused while one runs";
  EXPECT_TRUE(QTest::qWaitFor([&] { return rec.done; }, 20000));
  EXPECT_TRUE(rec.ok);
  EXPECT_FALSE(rec.cancelled);
  EXPECT_EQ(rec.frames, 11); // t = 0 and 10 output intervals
  EXPECT_GT(rec.progress, 0);
  EXPECT_EQ(rec.warnings, 1);
  EXPECT_EQ(rec.frame_thread, QThread::currentThreadId()) << "frames must arrive on the GUI thread";
  const auto h = si::io::read_history_csv(dir / "histories.csv");
  EXPECT_EQ(h.rows(), 51u); // 50 cycles + t = 0
  EXPECT_EQ(si::io::list_frames(dir).size(), 11u);
  EXPECT_FALSE(rc.running());
}

TEST(Worker, PauseBlocksTheSolverAndCancelReturnsControlQuickly) {
  RunController rc;
  SyntheticRunOptions opt;
  opt.cycles_per_output = 20;
  opt.cycle_wall = std::chrono::microseconds(5000); // 10 x 20 cycles x 5 ms = 1 s of run
  rc.set_run_function(make_synthetic_run(opt));
  Recorder rec;
  rec.attach(rc);
  const auto dir = fresh_dir("worker_cancel");
  ASSERT_TRUE(rc.start(small_case(), dir));
  ASSERT_TRUE(QTest::qWaitFor([&] { return rec.frames >= 2; }, 10000));
  rc.pause();
  QTest::qWait(100);
  const int frames_paused = rec.frames, progress_paused = rec.progress;
  QTest::qWait(300);
  EXPECT_EQ(rec.frames, frames_paused) << "no frame while paused";
  EXPECT_LE(rec.progress, progress_paused + 1);
  EXPECT_TRUE(rc.paused());
  QElapsedTimer clock;
  clock.start();
  rc.cancel(); // also releases the paused solver
  EXPECT_TRUE(QTest::qWaitFor([&] { return rec.done; }, 5000));
  EXPECT_LT(clock.elapsed(), 1000) << "cancel must return control within one output interval";
  EXPECT_TRUE(rec.cancelled);
  EXPECT_LT(rec.frames, 11);
  const auto h = si::io::read_history_csv(dir / "histories.csv");
  EXPECT_GT(h.rows(), 1u);
  EXPECT_LT(h.rows(), 201u);
  ASSERT_NE(h.find("time_s"), nullptr);
  EXPECT_LT(h.find("time_s")->values.back(), 1.0e-3);
  // The folder is readable: every frame the GUI received is listed and loads.
  const si::io::ResultReader reader(dir);
  EXPECT_EQ(static_cast<int>(reader.frames().size()), rec.frames);
  const si::Frame last = reader.load(reader.frames().size() - 1);
  ASSERT_TRUE(last.shell.has_value());
  EXPECT_EQ(last.shell->quads.size(), 64u);
}

TEST(CaseForm, RoundTripsEveryFieldItShows) {
  CaseForm form;
  si::Case c = small_case();
  c.projectile.velocity_m_s = 154.5;
  c.target.kind = si::TargetKind::half_ring;
  c.target.layers = 3;
  c.target.layer_angles_deg = {0, 45, -45};
  c.euler.symmetry = si::Symmetry::half;
  c.target.springs.directions = "xyz";
  c.output.fields = {"damage_mean", "displacement"};
  form.set_case(c);
  const si::Case back = form.to_case();
  EXPECT_EQ(back.name, c.name);
  EXPECT_DOUBLE_EQ(back.run.end_time_s, c.run.end_time_s);
  EXPECT_DOUBLE_EQ(back.projectile.velocity_m_s, 154.5);
  EXPECT_NEAR(back.projectile.length_m, c.projectile.length_m, 1e-8);
  EXPECT_EQ(back.target.kind, si::TargetKind::half_ring);
  EXPECT_EQ(back.target.layer_angles_deg, c.target.layer_angles_deg);
  EXPECT_EQ(back.euler.symmetry, si::Symmetry::half);
  EXPECT_EQ(back.target.springs.directions, "xyz");
  EXPECT_EQ(back.output.fields, c.output.fields);
}

TEST(CaseForm, ShowsEveryFieldOfTheShippedCasesIncludingMaterialCards) {
  // The form gives back exactly the case it was given: same resolved TOML, every key.
  for (const char* name : {"plate_154_coarse.toml", "wilbeck_117_coarse.toml",
                           "halfring_side_130_coarse.toml", "plate_springs_154_coarse.toml"}) {
    const si::Case c = load_case_file(fs::path(SI_SOURCE_DIR) / "resources/cases" / name);
    CaseForm form;
    form.set_case(c);
    EXPECT_EQ(si::io::case_to_toml(form.to_case()), si::io::case_to_toml(c)) << name;
  }
  // Every key of the resolved TOML has an input named after it.
  CaseForm shown;
  std::istringstream toml(si::io::case_to_toml(
      load_case_file(fs::path(SI_SOURCE_DIR) / "resources/cases/plate_springs_154_coarse.toml")));
  std::string line, section;
  int keys = 0;
  while (std::getline(toml, line)) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    std::string k = line.substr(0, line.find_first_of(" ="));
    if (k == "name" || (k == "type" && section.size() > 8 &&
                        section.compare(section.size() - 8, 8, "resolved") == 0))
      continue; // the run name has its own input; material names and types are not edited here
    std::string full = section + "." + k;
    if (full == "projectile.resolved.eos.type") full = "projectile.resolved.eos.kind";
    // One density: the EOS reference density is projectile.density_kg_m3 (case reader's rule).
    if (full == "projectile.resolved.density_kg_m3") full = "projectile.density_kg_m3";
    if (k == "aim_point_m" || k == "cells") full += ".x";
    ++keys;
    EXPECT_NE(shown.field(QString::fromStdString(full)), nullptr) << "no input for " << full;
  }
  EXPECT_GT(keys, 80);

  // An edited card value travels through save and load.
  CaseForm form;
  form.set_case(load_case_file(fs::path(SI_SOURCE_DIR) / "resources/cases/plate_154_coarse.toml"));
  form.field("target.resolved.xt")->setProperty("value", 700.0); // MPa
  form.field("projectile.resolved.eos.c0")->setProperty("value", -0.5);
  const auto file = fresh_dir("form_card") / "edited.toml";
  fs::create_directories(file.parent_path());
  save_case_file(form.to_case(), file);
  const si::Case back = load_case_file(file);
  EXPECT_DOUBLE_EQ(back.target.resolved.xt, 700e6);
  EXPECT_DOUBLE_EQ(back.projectile.resolved.eos.polynomial.c[0], -0.5e6);
}

// Every key of the table (io/case_keys.hpp) has its input, labelled, explained and ranged from the
// table: a key added there shows up here without form code.
TEST(CaseForm, BuildsOneInputPerTableKeyWithItsLabelHelpAndRange) {
  CaseForm form;
  int inputs = 0;
  for (const si::io::CaseKey& k : si::io::case_keys()) {
    const QString key = QString::fromStdString(k.dotted());
    SCOPED_TRACE(k.dotted());
    const bool array =
        si::io::type_name(k).starts_with("[int") || si::io::type_name(k) == "[float, float]";
    QWidget* w = form.field(array ? key + ".x" : key);
    ASSERT_NE(w, nullptr);
    ++inputs;
    EXPECT_TRUE(w->toolTip().startsWith(key)) << w->toolTip().toStdString();
    EXPECT_TRUE(w->toolTip().contains(QString::fromUtf8(k.help.data(), int(k.help.size()))));
    EXPECT_TRUE(w->toolTip().contains(QString::fromStdString(si::io::accepted_text(k))));
    // The row's label starts with the table's label (the form adds axis and display unit).
    auto* layout = qobject_cast<QFormLayout*>(w->parentWidget()->layout());
    ASSERT_NE(layout, nullptr);
    const std::string_view name = k.label.substr(0, k.label.find(" ("));
    if (auto* label = qobject_cast<QLabel*>(layout->labelForField(w))) {
      EXPECT_TRUE(label->text().startsWith(QString::fromUtf8(name.data(), int(name.size()))))
          << label->text().toStdString();
    }
    if (auto* combo = qobject_cast<QComboBox*>(w)) {
      ASSERT_EQ(combo->count(), static_cast<int>(k.choices.size()));
      for (const auto& ch : k.choices)
        EXPECT_GE(combo->findText(QString::fromUtf8(ch.name.data(), int(ch.name.size()))), 0);
    }
    // A closed bound is the spin box's limit; an open one lies one display step inside.
    const double scale = w->property("si_scale").isValid() ? w->property("si_scale").toDouble() : 1;
    double lo = 0, hi = 0, step = 0;
    if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) {
      lo = d->minimum() / scale;
      hi = d->maximum() / scale;
      step = 1.001 * std::pow(10.0, -d->decimals()) / scale;
    } else if (auto* n = qobject_cast<QSpinBox*>(w)) {
      lo = n->minimum();
      hi = n->maximum();
    } else {
      continue;
    }
    if (std::isfinite(k.range.lo)) {
      EXPECT_TRUE(k.range.contains(lo)) << lo;
      EXPECT_NEAR(lo, k.range.lo, k.range.lo_open ? step : 1e-12) << lo;
    }
    if (std::isfinite(k.range.hi)) {
      EXPECT_TRUE(k.range.contains(hi)) << hi;
      EXPECT_NEAR(hi, k.range.hi, k.range.hi_open ? step : 1e-12) << hi;
    }
  }
  EXPECT_EQ(inputs, static_cast<int>(si::io::case_keys().size()));
}

TEST(CaseForm, RejectsABadFieldWithAMessageNamingIt) {
  CaseForm form;
  form.set_case(small_case());
  auto* angles = form.field("target.layer_angles_deg");
  ASSERT_NE(angles, nullptr);
  angles->setProperty("text", "0, 45, abc");
  QString message;
  EXPECT_FALSE(form.validate(message));
  EXPECT_TRUE(message.contains("target.layer_angles_deg")) << message.toStdString();
  EXPECT_TRUE(message.contains("abc")) << message.toStdString();
  angles->setProperty("text", "0, 45");
  EXPECT_FALSE(form.validate(message));
  EXPECT_TRUE(message.contains("one angle per layer")) << message.toStdString();
  angles->setProperty("text", "0 0 0 0 0 0");
  EXPECT_TRUE(form.validate(message)) << message.toStdString();
  // A check only the case reader knows: the material must exist.
  form.field("target.material")->setProperty("text", "no_such_laminate");
  EXPECT_FALSE(form.validate(message));
  EXPECT_TRUE(message.contains("no_such_laminate")) << message.toStdString();
}

TEST(Fringes, OfferDamagePerDirectionLayersDisplacementAndResultants) {
  si::Frame f;
  f.shell = synthetic_shell(4, 0.6, 0.5);
  f.shell->cell_fields.push_back({"damage_a_ip1", "1", 1, std::vector<double>(16, 0.0)});
  f.shell->cell_fields.push_back({"eroded", "1", 1, std::vector<double>(16, 0.0)});
  const auto fr = fringes_of(f);
  std::vector<std::string> fields;
  for (const auto& x : fr)
    fields.push_back(x.field + (x.component >= 0 ? "#" + std::to_string(x.component) : ""));
  const std::vector<std::string> expected{"damage_mean",  "damage_a",      "damage_b",
                                          "damage_s",     "failed_layers", "displacement#2",
                                          "displacement", "N_xx",          "damage_a_ip1"};
  EXPECT_EQ(fields, expected);
  EXPECT_EQ(fr.back().label, "Damage a, ply 1");
  EXPECT_EQ(fr[7].label, "Stress resultant N_xx [N/m]");
}

// The preview shows the grid the run will use (the driver's own sizing), not a made-up one, and
// the projectile in it with about its volume.
TEST(CasePreview, ShowsTheRunsGrid) {
  for (const char* name : {"plate_154", "wilbeck_117"}) {
    const si::Case c = si::io::load_case(std::filesystem::path(SI_RESOURCE_DIR) / "cases" /
                                         (std::string(name) + ".toml"));
    const si::Frame f = si::studio::case_preview(c);
    ASSERT_TRUE(f.grid.has_value());
    const si::GridSpec g = c.target.kind == si::TargetKind::rigid_plate
                               ? si::driver::make_rigid_plate_model(c).grid
                               : si::driver::coupled_grid(c);
    EXPECT_EQ(f.grid->cells, g.cells) << name;
    EXPECT_EQ(f.grid->origin, g.origin) << name;
    double filled = 0;
    for (double v : f.grid->cell_fields.at(0).values) filled += v;
    const double h = g.spacing[0];
    const double cyl = std::numbers::pi * 0.25 * c.projectile.diameter_m * c.projectile.diameter_m *
                       c.projectile.length_m;
    // The modelled part: coupled runs honour the symmetry too (the paper plate is a quarter).
    const double sym = c.euler.symmetry == si::Symmetry::quarter ? 0.25
                       : c.euler.symmetry == si::Symmetry::half  ? 0.5
                                                                 : 1.0;
    EXPECT_NEAR(filled * h * h * h / (sym * cyl), 1.0, 0.15) << name;
  }
}
