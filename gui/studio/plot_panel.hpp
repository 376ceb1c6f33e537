#pragma once
// Force, boundary-reaction and energy plots (Qt Charts) of a run's History, with a vertical cursor
// at the time shown in the 3-D view. Columns are sorted into the three charts by name.
#include "core/history.hpp"
#include "io/results/field_history.hpp"

#include <QWidget>
#include <filesystem>

class QChart;
class QLineSeries;
class QValueAxis;

namespace si::studio {

enum class PlotGroup { force, reaction, energy, none };
/// Which chart a history column belongs to ("time*" and unrelated columns: none).
PlotGroup plot_group(const std::string& column_name, const std::string& unit);

class PlotPanel : public QWidget {
  Q_OBJECT
public:
  explicit PlotPanel(QWidget* parent = nullptr);

  /// Plots every force, reaction and energy column against the first "time*" column.
  /// `label` prefixes the series names (compare mode: two runs in the same charts).
  void set_history(const si::History& h, const QString& label = {});
  void add_history(const si::History& h, const QString& label);
  void clear();
  /// Shows the history of one element or node in a fourth chart (shown on first use), replacing
  /// the one shown before; run histories (set_history) leave it alone. Series name:
  /// "element 17: damage_mean" (the column name: damage_mean, displacement_z, ...).
  void set_field_history(const si::io::FieldHistory& h);
  void clear_field_history();
  /// Points of a series as plotted (x in ms).
  QList<QPointF> series_data(const QString& name) const;
  void set_cursor_time(double time_s);
  double cursor_time() const { return cursor_s_; }

  QStringList series_names() const;
  int series_points(const QString& name) const; ///< -1 when there is no such series
  /// CSV of the plotted series: one block per run, time_s then the columns.
  void export_csv(const std::filesystem::path& path) const;

private:
  struct Chart {
    QChart* chart = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
    QLineSeries* cursor = nullptr;
    double ymin = 0, ymax = 1, xmax_ms = 0;
    bool empty = true;
  };
  void update_cursor(Chart& c);
  static constexpr int kHistory = 3; ///< index of the element/node history chart
  void reset_chart(Chart& c);
  Chart charts_[4];
  QWidget* history_view_ = nullptr;
  std::vector<std::pair<QString, si::History>> runs_;
  double cursor_s_ = 0;
};

} // namespace si::studio
