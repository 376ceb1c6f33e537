#include "studio/reactions.hpp"

#include "studio/main_window.hpp"
#include "studio/run_controller.hpp"

#include <QAction>
#include <QMenu>

namespace si::studio {

Reaction::Reaction(QAction* action, MainWindow& window)
    : QObject(action), action_(action), window_(window) {
  connect(action, &QAction::triggered, this, [this] { on_triggered(); });
}

void OpenCaseReaction::on_triggered() {
  const QString p = window_.prompt(PromptKind::open_file, tr("Open case"), "Cases (*.toml)");
  if (!p.isEmpty()) window_.load_case(p);
}

void SaveCaseReaction::on_triggered() {
  const QString p = window_.prompt(PromptKind::save_file, tr("Save case"), "Cases (*.toml)");
  if (!p.isEmpty()) window_.save_case(p);
}

void OpenResultReaction::on_triggered() {
  const QString p = window_.prompt(PromptKind::open_directory, tr("Open result folder"), {});
  if (!p.isEmpty()) window_.open_result(p);
}

void CompareReaction::on_triggered() {
  const QString p = window_.prompt(PromptKind::open_directory, tr("Compare with run"), {});
  if (!p.isEmpty()) window_.compare_with(p);
}

void ExportPngReaction::on_triggered() {
  const QString p = window_.prompt(PromptKind::save_file, tr("Export image"), "PNG (*.png)");
  if (!p.isEmpty()) window_.export_png(p);
}

void ExportAnimationReaction::on_triggered() {
  const QString p =
      window_.prompt(PromptKind::save_file, tr("Export animation"), "Movies (*.ogv *.mp4 *.gif)");
  if (!p.isEmpty()) window_.export_animation(p);
}

void ExportCsvReaction::on_triggered() {
  const QString p =
      window_.prompt(PromptKind::save_file, tr("Export plotted series"), "CSV (*.csv)");
  if (!p.isEmpty()) window_.export_csv(p);
}

RunReaction::RunReaction(QAction* action, MainWindow& window) : Reaction(action, window) {
  auto* rc = window.controller();
  connect(rc, &RunController::started, action, [action] { action->setEnabled(false); });
  connect(rc, &RunController::finished, action, [action] { action->setEnabled(true); });
}
void RunReaction::on_triggered() {
  window_.start_run();
}

PauseReaction::PauseReaction(QAction* action, MainWindow& window) : Reaction(action, window) {
  action->setEnabled(false);
  auto* rc = window.controller();
  connect(rc, &RunController::started, action, [action] {
    action->setEnabled(true);
    action->setText(tr("Pause"));
  });
  connect(rc, &RunController::finished, action, [action] {
    action->setEnabled(false);
    action->setText(tr("Pause"));
  });
}
void PauseReaction::on_triggered() {
  window_.toggle_pause();
  action_->setText(window_.controller()->paused() ? tr("Resume") : tr("Pause"));
}

CancelReaction::CancelReaction(QAction* action, MainWindow& window) : Reaction(action, window) {
  action->setEnabled(false);
  auto* rc = window.controller();
  connect(rc, &RunController::started, action, [action] { action->setEnabled(true); });
  connect(rc, &RunController::finished, action, [action] { action->setEnabled(false); });
}
void CancelReaction::on_triggered() {
  window_.cancel_run();
}

void PreviewReaction::on_triggered() {
  window_.preview_case();
}

void SyntheticRunReaction::on_triggered() {
  window_.use_synthetic_run(action_->isChecked());
}

RecentFilesReaction::RecentFilesReaction(QMenu* menu, MainWindow& window)
    : QObject(menu), menu_(menu), window_(window) {
  connect(&window, &MainWindow::recent_files_changed, this, &RecentFilesReaction::rebuild);
  rebuild();
}

void RecentFilesReaction::rebuild() {
  menu_->clear();
  const QStringList files = window_.recent_files();
  for (int i = 0; i < files.size(); ++i) {
    auto* a = menu_->addAction(QString("&%1 %2").arg(i + 1).arg(files[i]));
    a->setObjectName(QString("actionRecent%1").arg(i));
    const QString path = files[i];
    connect(a, &QAction::triggered, &window_, [this, path] { window_.load_case(path); });
  }
  menu_->setEnabled(!files.isEmpty());
}

} // namespace si::studio
