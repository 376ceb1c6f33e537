#pragma once
// Force, boundary-reaction and energy-balance plots (Qt Charts) of a run's History, with a vertical
// cursor at the time shown in the 3-D view. Columns are sorted into the charts by name: force,
// reactions, and one chart per energy term (si::render::energy_chart). Axes show the SI prefix the
// data call for on round ticks (si::render::nice_axis); legends sit at the side with full names.
// Each chart exports to PNG, SVG and CSV (context menu, or export_chart).
#include "core/history.hpp"
#include "io/results/field_history.hpp"
#include "io/results/field_line.hpp"
#include "render/plot_axes.hpp"

#include <QImage>
#include <QWidget>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace si::studio {

enum class PlotGroup { force, reaction, energy, none };
/// Which chart group a history column belongs to ("time*" and unrelated columns: none).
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
  /// Shows the history of one element or node in its own chart (shown on first use), replacing
  /// the one shown before; run histories (set_history) leave it alone. Series name:
  /// "element 17: damage_mean" (the column name: damage_mean, displacement_z, ...).
  void set_field_history(const si::io::FieldHistory& h);
  void clear_field_history(); ///< and the line profile
  /// Shows a field along a probe line (arc length in mm on x) in its own chart "chartLine",
  /// replacing the one before; samples outside the grid are left out. Series name:
  /// "pressure along the line, t = 0.300 ms".
  void set_line_profile(const si::io::LineProfile& p, double time_s);
  /// Points of a series: x in ms, y in the column's own (SI) unit, whatever the axis shows.
  QList<QPointF> series_data(const QString& name) const;
  void set_cursor_time(double time_s);
  double cursor_time() const { return cursor_s_; }

  QStringList series_names() const;
  int series_points(const QString& name) const; ///< -1 when there is no such series
  /// CSV of the plotted series: one block per run, time_s then the columns.
  void export_csv(const std::filesystem::path& path) const;

  /// Object names of the charts shown now: "chartForce", "chartReactions", "chartEnergy_kinetic",
  /// ..., "chartEnergy_error", "chartHistory".
  QStringList chart_names() const;
  QChart* chart(const QString& name) const; ///< nullptr when there is no such chart
  /// The chart as drawn, `scale` times its on-screen size (white background).
  QImage chart_image(const QString& name, double scale = 1.0) const;
  /// Writes one chart: .png (2x its size), .svg (QSvgGenerator) or .csv (its series in SI units,
  /// si::render::write_plot_csv). Throws std::runtime_error (unknown chart or suffix, I/O).
  void export_chart(const QString& name, const std::filesystem::path& path) const;
  /// The round axis the chart shows now (unit, ticks): y axis, or x axis when `x` is set.
  const si::render::NiceAxis& axis(const QString& name, bool x = false) const;

private:
  struct Chart {
    QChart* chart = nullptr;
    QChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
    QLineSeries* cursor = nullptr;
    QString quantity;       ///< y axis quantity, "force"
    std::string unit;       ///< SI unit of the stored values ("N", "J", "1")
    double shown = 1.0;     ///< stored -> shown before the prefix (100 for a ratio in %)
    std::string shown_unit; ///< unit after `shown` ("%"), else `unit`
    std::vector<std::pair<QLineSeries*, QList<QPointF>>> data; ///< x ms, y stored unit
    si::render::NiceAxis ax, ay;
    std::string x_unit = "s"; ///< stored x: ms of time, or mm of arc length ("m")
    QString x_quantity = "time";
  };
  static constexpr int kEnergy0 = 2;                                    ///< first energy chart
  static constexpr int kHistory = kEnergy0 + si::render::kEnergyCharts; ///< element/node history
  static constexpr int kLine = kHistory + 1; ///< a field along a probe line
  static constexpr int kCharts = kLine + 1;
  static constexpr int kChartWidth = 460; ///< minimum, px: the plot and its side legend
  void make_chart(int i, const QString& title, const QString& name, const QString& quantity,
                  const std::string& unit);
  void add_export_actions(int i);
  void reset_chart(Chart& c);
  void add_series(Chart& c, const QString& name, const QString& shown, QList<QPointF> pts,
                  bool dashed);
  void rescale(Chart& c);
  void update_cursor(Chart& c);
  int chart_index(const QString& name) const;
  int chart_of(const std::string& column, const std::string& unit) const;
  void set_chart_width(int w); ///< the charts' minimum width, the panel's with them
  int chart_width_ = kChartWidth;
  Chart charts_[kCharts];
  std::vector<std::pair<QString, si::History>> runs_;
  double cursor_s_ = 0;
};

} // namespace si::studio
