#pragma once
// The threshold study panel: runs si::driver::find_threshold (the engine of `softimpact
// threshold`) on a worker thread, fills a live table of probes (velocity, verdict, eroded
// elements, residual gelatin velocity, peak and mean force) and plots the bracket narrowing
// probe by probe. The search folder is the CLI's (threshold.json, threshold.csv, v_<speed>/), so
// a cancelled study goes on with Resume here or `softimpact threshold ... --resume`.
#include "core/case.hpp"
#include "driver/threshold.hpp"

#include <QWidget>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QProgressBar;
class QPushButton;
class QScatterSeries;
class QSpinBox;
class QTableWidget;
class QChart;
class QChartView;
class QValueAxis;
class QVBoxLayout;

namespace si::studio {

class RunController;

/// One point of the bracket plot: after `probes` probes, the bracket (lo, hi) in m/s.
struct BracketStep {
  int probes = 0;
  double lo_m_s = 0, hi_m_s = 0;
};

class ThresholdPanel : public QWidget {
  Q_OBJECT
public:
  explicit ThresholdPanel(QWidget* parent = nullptr);
  ~ThresholdPanel() override; ///< cancels and joins a running search first

  /// Starts the search of `base` with the panel's bracket, tolerance, jobs, end rule and resume
  /// choice into `dir`. False (reason in log()) while one runs or for a target that is not a
  /// plate or half-ring; bad numbers are reported by the engine when it starts (finished()).
  bool start(const si::Case& base, const std::filesystem::path& dir);
  void cancel();
  bool running() const;
  /// The `softimpact` executable for jobs > 1 (each probe a child process, as the CLI's farm).
  void set_cli_executable(std::filesystem::path exe) { exe_ = std::move(exe); }
  /// Sets the inputs (tests and the command line): m/s.
  void set_bracket(double from_m_s, double to_m_s, double tol_m_s);
  void set_jobs(int jobs);
  void set_resume(bool on);

  const std::vector<si::driver::ThresholdProbe>& probes() const { return probes_; }
  const std::vector<BracketStep>& brackets() const { return brackets_; }
  const std::filesystem::path& search_dir() const { return dir_; }
  /// The result folder of table row `row` (a probe's v_<speed> folder).
  std::filesystem::path probe_folder(int row) const;
  QTableWidget* table() const { return table_; }
  QChartView* bracket_view() const { return chart_view_; }
  QLabel* status_label() const { return status_; }
  /// Reads a finished or cancelled search's threshold.json into the table and plot (no run).
  bool open_search(const std::filesystem::path& dir);

signals:
  /// Start pressed: the window validates its form and calls start().
  void start_requested();
  /// A row (or a probe point of the plot) was clicked: the window opens that result folder.
  void probe_activated(QString folder);
  void log(int level, QString message);
  /// The search ended: ok (no exception), cancelled (by Cancel), the engine's error otherwise.
  void finished(bool ok, bool cancelled, QString error);

private:
  void build_inputs(QVBoxLayout* top);
  void build_chart(QVBoxLayout* top);
  void connect_signals();
  void add_probe(const si::driver::ThresholdProbe& p);
  void add_bracket(double lo, double hi);
  void reset();
  void redraw_plot();
  void set_running(bool on);

  QDoubleSpinBox *from_, *to_, *tol_;
  QSpinBox* jobs_;
  QComboBox* end_rule_;
  QCheckBox* resume_;
  QPushButton *start_, *cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  QChart* chart_;
  QChartView* chart_view_;
  QValueAxis *ax_, *ay_;
  QLineSeries *lo_series_, *hi_series_;
  QScatterSeries *held_, *through_;
  RunController* controller_;
  std::filesystem::path dir_, exe_;
  std::vector<si::driver::ThresholdProbe> probes_;
  std::vector<BracketStep> brackets_;
  si::driver::ThresholdResult result_;
  std::shared_ptr<si::driver::ThresholdResult> pending_; ///< written by the worker
};

} // namespace si::studio
