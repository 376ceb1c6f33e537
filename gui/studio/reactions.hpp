#pragma once
// The window's actions as small classes (ParaView's "reactions"): each owns one QAction, keeps its
// enabled state in step with the run, and calls one MainWindow operation.
#include <QObject>

class QAction;
class QMenu;

namespace si::studio {

class MainWindow;

class Reaction : public QObject {
  Q_OBJECT
public:
  Reaction(QAction* action, MainWindow& window);
  QAction* action() const { return action_; }

protected:
  virtual void on_triggered() = 0;
  QAction* action_;
  MainWindow& window_;
};

class OpenCaseReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
class SaveCaseReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
class OpenResultReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
class CompareReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
class ExportPngReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
class ExportAnimationReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
class ExportCsvReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
/// Enabled while no run is going.
class RunReaction : public Reaction {
public:
  RunReaction(QAction* action, MainWindow& window);
  void on_triggered() override;
};
/// Enabled during a run; the text follows the state (Pause / Resume).
class PauseReaction : public Reaction {
public:
  PauseReaction(QAction* action, MainWindow& window);
  void on_triggered() override;
};
class CancelReaction : public Reaction {
public:
  CancelReaction(QAction* action, MainWindow& window);
  void on_triggered() override;
};
class PreviewReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
/// Checkable: synthetic demo run instead of the solver.
class SyntheticRunReaction : public Reaction {
public:
  using Reaction::Reaction;
  void on_triggered() override;
};
/// Fills a menu with the recent case files (QSettings "recentCases").
class RecentFilesReaction : public QObject {
  Q_OBJECT
public:
  RecentFilesReaction(QMenu* menu, MainWindow& window);
  void rebuild();

private:
  QMenu* menu_;
  MainWindow& window_;
};

} // namespace si::studio
