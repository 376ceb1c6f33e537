#include "studio/plot_panel.hpp"

#include <QChart>
#include <QChartView>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <fstream>

namespace si::studio {

PlotGroup plot_group(const std::string& name, const std::string& unit) {
  auto has = [&](const char* s) { return name.find(s) != std::string::npos; };
  if (name.rfind("time", 0) == 0) return PlotGroup::none;
  if (has("reaction")) return PlotGroup::reaction;
  if (unit == "1") return PlotGroup::none; // ratios (energy error, t_N): not on the J axis
  if (has("energy") || has("work") || unit == "J") return PlotGroup::energy;
  if (has("force") || unit == "N") return PlotGroup::force;
  return PlotGroup::none;
}

namespace {
const si::HistoryColumn* time_column(const si::History& h) {
  for (const auto& c : h.columns())
    if (c.name.rfind("time", 0) == 0) return &c;
  return nullptr;
}
} // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("plotPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  const char* titles[4] = {"Contact force", "Boundary reactions", "Energies", "Element history"};
  const char* names[4] = {"chartForce", "chartReactions", "chartEnergies", "chartHistory"};
  const char* units[4] = {"N", "N", "J", "1"};
  for (int i = 0; i < 4; ++i) {
    auto& c = charts_[i];
    c.chart = new QChart();
    c.chart->setTitle(tr(titles[i]));
    c.chart->legend()->setAlignment(Qt::AlignBottom);
    c.chart->legend()->setShowToolTips(true); // full names where the legend truncates
    QFont legend_font = c.chart->legend()->font();
    legend_font.setPointSizeF(legend_font.pointSizeF() * 0.8);
    c.chart->legend()->setFont(legend_font);
    c.x = new QValueAxis(c.chart);
    c.x->setTitleText(tr("time [ms]"));
    c.y = new QValueAxis(c.chart);
    c.y->setTitleText(QString("[%1]").arg(units[i]));
    c.chart->addAxis(c.x, Qt::AlignBottom);
    c.chart->addAxis(c.y, Qt::AlignLeft);
    auto* view = new QChartView(c.chart, this);
    view->setObjectName(names[i]);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(150);
    view->setMinimumWidth(440);
    layout->addWidget(view);
    if (i == kHistory) history_view_ = view;
  }
  history_view_->hide();
  clear();
  reset_chart(charts_[kHistory]);
}

void PlotPanel::reset_chart(Chart& c) {
  c.chart->removeAllSeries(); // deletes them, the cursor too
  c.cursor = new QLineSeries();
  c.cursor->setName("cursor");
  c.cursor->setObjectName("cursor");
  c.cursor->setPen(QPen(Qt::darkGray, 1, Qt::DashLine));
  c.chart->addSeries(c.cursor);
  c.cursor->attachAxis(c.x);
  c.cursor->attachAxis(c.y);
  c.chart->legend()->markers(c.cursor).first()->setVisible(false);
  c.ymin = 0;
  c.ymax = 1;
  c.empty = true;
  c.xmax_ms = 0;
  c.x->setRange(0, 1);
  c.y->setRange(0, 1);
}

void PlotPanel::clear() {
  runs_.clear();
  for (int i = 0; i < kHistory; ++i) reset_chart(charts_[i]);
}

void PlotPanel::clear_field_history() {
  reset_chart(charts_[kHistory]);
  history_view_->hide();
}

void PlotPanel::set_field_history(const si::io::FieldHistory& h) {
  auto& c = charts_[kHistory];
  reset_chart(c);
  const bool element = h.entity == si::io::Entity::element;
  const QString name = QString("%1 %2: %3")
                           .arg(element ? "element" : "node")
                           .arg(h.id)
                           .arg(QString::fromStdString(h.column));
  c.chart->setTitle(tr("%1 history").arg(element ? tr("Element") : tr("Node")));
  c.y->setTitleText(
      QString("%1 [%2]").arg(QString::fromStdString(h.column), QString::fromStdString(h.unit)));
  auto* s = new QLineSeries();
  s->setName(name);
  s->setObjectName(name);
  s->setPointsVisible(true); // one point per frame: the markers show where the data are
  QList<QPointF> pts;
  for (std::size_t i = 0; i < h.time_s.size(); ++i) pts.append({h.time_s[i] * 1e3, h.value[i]});
  s->replace(pts);
  c.chart->addSeries(s);
  s->attachAxis(c.x);
  s->attachAxis(c.y);
  if (!h.value.empty()) {
    const auto [lo, hi] = std::minmax_element(h.value.begin(), h.value.end());
    const double pad = 0.05 * std::max(*hi - *lo, 1e-30);
    c.ymin = *lo - pad;
    c.ymax = *hi + pad;
    c.empty = false;
    c.xmax_ms = h.time_s.back() * 1e3;
    c.x->setRange(std::min(0.0, h.time_s.front() * 1e3), c.xmax_ms > 0 ? c.xmax_ms : 1.0);
    c.y->setRange(c.ymin, c.ymax);
  }
  update_cursor(c);
  history_view_->show();
}

QList<QPointF> PlotPanel::series_data(const QString& name) const {
  for (const auto& c : charts_)
    for (auto* s : c.chart->series())
      if (s != c.cursor && s->objectName() == name) return static_cast<QLineSeries*>(s)->points();
  return {};
}

void PlotPanel::set_history(const si::History& h, const QString& label) {
  clear();
  add_history(h, label);
}

void PlotPanel::add_history(const si::History& h, const QString& label) {
  runs_.emplace_back(label, h);
  const auto* t = time_column(h);
  if (!t) return;
  const bool second = runs_.size() > 1;
  for (const auto& col : h.columns()) {
    const PlotGroup g = plot_group(col.name, col.unit);
    if (g == PlotGroup::none) continue;
    auto& c = charts_[static_cast<int>(g)];
    auto* s = new QLineSeries();
    const QString name =
        (label.isEmpty() ? QString() : label + ": ") + QString::fromStdString(col.name);
    // The legend shows short names; objectName keeps the column name for lookups.
    QString shown = name;
    if (g == PlotGroup::energy) shown.replace("energy_", "");
    if (g == PlotGroup::reaction) shown.replace("reaction_", "");
    s->setName(shown);
    s->setObjectName(name);
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(col.values.size()));
    for (std::size_t r = 0; r < col.values.size(); ++r) {
      pts.append({t->values[r] * 1e3, col.values[r]});
      if (c.empty) {
        c.ymin = c.ymax = col.values[r];
        c.empty = false;
      }
      c.ymin = std::min(c.ymin, col.values[r]);
      c.ymax = std::max(c.ymax, col.values[r]);
    }
    s->replace(pts);
    if (second) {
      QPen pen = s->pen();
      pen.setStyle(Qt::DashLine);
      s->setPen(pen);
    }
    c.chart->addSeries(s);
    s->attachAxis(c.x);
    s->attachAxis(c.y);
    // Clicking a legend entry hides or shows its curve (the energy chart has a dozen).
    for (auto* marker : c.chart->legend()->markers(s))
      connect(marker, &QLegendMarker::clicked, s, [s, marker] {
        s->setVisible(!s->isVisible());
        marker->setVisible(true); // hiding the series hides its marker too
        marker->setLabelBrush(s->isVisible() ? Qt::black : Qt::gray);
      });
    const double tmax = t->values.empty() ? 1e-3 : t->values.back();
    c.xmax_ms = std::max(c.xmax_ms, tmax * 1e3);
    c.x->setRange(0, c.xmax_ms > 0 ? c.xmax_ms : 1.0);
    const double pad = 0.05 * std::max(c.ymax - c.ymin, 1e-30);
    c.y->setRange(c.ymin - pad, c.ymax + pad);
  }
  for (auto& c : charts_) update_cursor(c);
}

void PlotPanel::update_cursor(Chart& c) {
  c.cursor->replace(QList<QPointF>{{cursor_s_ * 1e3, c.y->min()}, {cursor_s_ * 1e3, c.y->max()}});
}

void PlotPanel::set_cursor_time(double time_s) {
  cursor_s_ = time_s;
  for (auto& c : charts_) update_cursor(c);
}

QStringList PlotPanel::series_names() const {
  QStringList out;
  for (const auto& c : charts_)
    for (auto* s : c.chart->series())
      if (s != c.cursor) out << s->objectName();
  return out;
}

int PlotPanel::series_points(const QString& name) const {
  for (const auto& c : charts_)
    for (auto* s : c.chart->series())
      if (s != c.cursor && s->objectName() == name)
        return static_cast<int>(static_cast<QLineSeries*>(s)->count());
  return -1;
}

void PlotPanel::export_csv(const std::filesystem::path& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out.precision(10);
  for (const auto& [label, h] : runs_) {
    const auto* t = time_column(h);
    if (!t) continue;
    std::vector<const si::HistoryColumn*> cols{t};
    for (const auto& c : h.columns())
      if (plot_group(c.name, c.unit) != PlotGroup::none) cols.push_back(&c);
    if (!label.isEmpty()) out << "# " << label.toStdString() << '\n';
    for (std::size_t i = 0; i < cols.size(); ++i)
      out << (i ? "," : "") << cols[i]->name
          << (cols[i]->unit.empty() ? "" : " [" + cols[i]->unit + "]");
    out << '\n';
    for (std::size_t r = 0; r < h.rows(); ++r)
      for (std::size_t i = 0; i < cols.size(); ++i)
        out << cols[i]->values[r] << (i + 1 < cols.size() ? "," : "\n");
  }
}

} // namespace si::studio
