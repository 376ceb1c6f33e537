#include "render/plots.hpp"

#include "io/results/history_io.hpp"
#include "render/detail.hpp"
#include "render/plot_axes.hpp"

#include <cmath>
#include <fmt/core.h>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vtkAxis.h>
#include <vtkChart.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSVGExporter.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

namespace si::render {

std::array<double, 3> series_colour(std::size_t i) {
  static constexpr std::array<std::array<double, 3>, 8> tab10{{{0.122, 0.467, 0.706},
                                                               {1.000, 0.498, 0.055},
                                                               {0.173, 0.627, 0.173},
                                                               {0.839, 0.153, 0.157},
                                                               {0.580, 0.404, 0.741},
                                                               {0.549, 0.337, 0.294},
                                                               {0.890, 0.467, 0.761},
                                                               {0.498, 0.498, 0.498}}};
  return tab10[i % tab10.size()];
}

namespace {

struct Axes {
  NiceAxis x, y;
};

/// Round axes over every series, in the spec's units when it names them.
Axes plot_axes(const PlotSpec& spec) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : spec.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!(x0 <= x1)) x0 = x1 = y0 = y1 = 0;
  return {nice_axis(x0, x1, spec.x_unit, 7), nice_axis(y0, y1, spec.y_unit, 6)};
}

void set_axis(vtkAxis* axis, const std::string& quantity, const std::string& unit,
              const NiceAxis& a, int height) {
  axis->SetTitle(unit.empty() ? quantity : axis_title(quantity, a.scale.unit));
  axis->GetTitleProperties()->SetFontSize(std::max(11, height / 45));
  axis->GetLabelProperties()->SetFontSize(std::max(10, height / 52));
  vtkNew<vtkDoubleArray> at;
  vtkNew<vtkStringArray> labels;
  for (double v : a.ticks) {
    at->InsertNextValue(v);
    labels->InsertNextValue(a.label(v));
  }
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(a.lo(), a.hi());
  axis->SetCustomTickPositions(at, labels);
}

void add_series(vtkChartXY* chart, const Series& s, const Axes& ax) {
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> xa, ya;
  xa->SetName("x");
  ya->SetName(s.label.c_str());
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    xa->InsertNextValue(s.x[i] * ax.x.scale.factor);
    ya->InsertNextValue(s.y[i] * ax.y.scale.factor);
  }
  table->AddColumn(xa);
  table->AddColumn(ya);
  vtkPlot* p = chart->AddPlot(s.points ? vtkChart::POINTS : vtkChart::LINE);
  p->SetInputData(table, 0, 1);
  p->SetColor(static_cast<unsigned char>(std::lround(255 * s.colour[0])),
              static_cast<unsigned char>(std::lround(255 * s.colour[1])),
              static_cast<unsigned char>(std::lround(255 * s.colour[2])), 255);
  p->SetWidth(s.points ? 1.0f : 2.5f);
  if (auto* pts = vtkPlotPoints::SafeDownCast(p); pts && s.points) {
    pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    pts->SetMarkerSize(12.0f);
  }
}

/// The chart in an off-screen context view, rendered once.
struct ChartScene {
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  ChartScene(const PlotSpec& spec, int width, int height) {
    bool any = false;
    for (const auto& s : spec.series) any = any || !s.x.empty();
    if (!any) throw std::invalid_argument("plot '" + spec.title + "' has no data");
    view->GetRenderWindow()->SetOffScreenRendering(1);
    view->GetRenderWindow()->SetSize(width, height);
    view->GetRenderer()->SetBackground(1, 1, 1);
    view->GetScene()->AddItem(chart);
    chart->SetTitle(spec.title);
    chart->GetTitleProperties()->SetFontSize(std::max(12, height / 36));
    chart->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
    const Axes ax = plot_axes(spec);
    set_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label, spec.x_unit, ax.x, height);
    set_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label, spec.y_unit, ax.y, height);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(std::max(10, height / 50));
    chart->GetLegend()->GetLabelProperties()->SetColor(0, 0, 0);
    for (const auto& s : spec.series)
      if (!s.x.empty() && s.x.size() == s.y.size()) add_series(chart, s, ax);
    view->GetRenderWindow()->Render();
  }
};

} // namespace

RenderedPlot render_plot_with_legend(const PlotSpec& spec, int width, int height) {
  ChartScene scene(spec, width, height);
  RenderedPlot out;
  out.image = detail::grab(scene.view->GetRenderWindow());
  const vtkRectf r = scene.chart->GetLegend()->GetBoundingRect(scene.view->GetContext());
  // Scene coordinates have their origin at the bottom left.
  out.legend_box = {static_cast<int>(std::floor(r.GetX())),
                    height - static_cast<int>(std::ceil(r.GetY() + r.GetHeight())),
                    static_cast<int>(std::ceil(r.GetX() + r.GetWidth())),
                    height - static_cast<int>(std::floor(r.GetY()))};
  return out;
}

Image render_plot(const PlotSpec& spec, int width, int height) {
  return render_plot_with_legend(spec, width, height).image;
}

void write_plot_svg(const PlotSpec& spec, const std::filesystem::path& svg, int width, int height) {
  ChartScene scene(spec, width, height);
  if (svg.has_parent_path()) std::filesystem::create_directories(svg.parent_path());
  vtkNew<vtkSVGExporter> exporter;
  exporter->SetRenderWindow(scene.view->GetRenderWindow());
  exporter->SetTextAsPath(false);
  exporter->SetDrawBackground(true);
  exporter->SetFileName(svg.string().c_str());
  exporter->Write();
  if (!std::filesystem::is_regular_file(svg) || std::filesystem::file_size(svg) == 0)
    throw std::runtime_error(svg.string() + ": cannot write");
}

void write_plot_csv(const PlotSpec& spec, const std::filesystem::path& csv) {
  if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path());
  std::ofstream out(csv);
  if (!out) throw std::runtime_error(csv.string() + ": cannot write");
  out.precision(10);
  auto name = [](const std::string& q, const std::string& u) {
    return u.empty() ? q : q + " [" + u + "]";
  };
  bool shared = !spec.series.empty();
  for (const auto& s : spec.series) shared = shared && s.x == spec.series.front().x;
  if (shared) {
    out << name(spec.x_label, spec.x_unit);
    for (const auto& s : spec.series) out << ',' << name(s.label, spec.y_unit);
    out << '\n';
    for (std::size_t i = 0; i < spec.series.front().x.size(); ++i) {
      out << spec.series.front().x[i];
      for (const auto& s : spec.series) out << ',' << s.y[i];
      out << '\n';
    }
  } else {
    out << "series," << name(spec.x_label, spec.x_unit) << ',' << name(spec.y_label, spec.y_unit)
        << '\n';
    for (const auto& s : spec.series)
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        out << '"' << s.label << "\"," << s.x[i] << ',' << s.y[i] << '\n';
  }
  if (!out) throw std::runtime_error(csv.string() + ": cannot write");
}

namespace {

Series column_series(const History& h, const HistoryColumn& time, const HistoryColumn& c,
                     double x_scale, double y_scale, std::size_t colour) {
  Series s;
  s.label = c.name;
  s.colour = series_colour(colour);
  for (std::size_t i = 0; i < h.rows(); ++i) {
    if (!std::isfinite(c.values[i]) || !std::isfinite(time.values[i])) continue;
    s.x.push_back(time.values[i] * x_scale);
    s.y.push_back(c.values[i] * y_scale);
  }
  return s;
}

/// Wilbeck's theory at 10 % porosity for `velocity_m_s` (the row within 0.5 m/s), as points: the
/// Hugoniot peak at t_N = 0, the stagnation plateau over 0.1..0.9, and the end of the load at 1.
std::optional<Series> wilbeck_points(const std::filesystem::path& csv, double velocity_m_s) {
  if (!(velocity_m_s > 0) || !std::filesystem::is_regular_file(csv)) return std::nullopt;
  const History ref = io::read_history_csv(csv);
  const auto *v = ref.find("V0_m_s"), *z = ref.find("porosity"), *rho = ref.find("rho0_kg_m3");
  const auto *peak = ref.find("P_N_peak"), *stag = ref.find("P_stag_MPa");
  if (!v || !z || !rho || !peak || !stag) return std::nullopt;
  for (std::size_t i = 0; i < ref.rows(); ++i) {
    if (std::abs(z->values[i] - 0.10) > 1e-9 || std::abs(v->values[i] - velocity_m_s) > 0.5)
      continue;
    Series s;
    s.label = fmt::format("Wilbeck theory, 10 % porosity, {:g} m/s", v->values[i]);
    s.points = true;
    const double plateau =
        stag->values[i] * 1e6 / (0.5 * rho->values[i] * v->values[i] * v->values[i]);
    s.x.push_back(0.0);
    s.y.push_back(peak->values[i]);
    for (int k = 1; k <= 9; ++k) {
      s.x.push_back(0.1 * k);
      s.y.push_back(plateau);
    }
    s.x.push_back(1.0);
    s.y.push_back(0.0);
    return s;
  }
  return std::nullopt;
}

} // namespace

namespace {

/// The energy balance: one chart per term (energy_chart), the error in %.
void energy_plots(const History& h, const HistoryColumn& time, const std::string& case_name,
                  std::vector<std::pair<std::string, PlotSpec>>& out) {
  std::array<PlotSpec, kEnergyCharts> charts;
  for (const auto& c : h.columns()) {
    const EnergyChart e = energy_chart(c.name);
    if (e == EnergyChart::none) continue;
    PlotSpec& p = charts[static_cast<std::size_t>(e)];
    const bool error = e == EnergyChart::error;
    Series s = column_series(h, time, c, 1.0, error ? 100.0 : 1.0, p.series.size());
    s.label = energy_series_name(c.name);
    p.series.push_back(std::move(s));
  }
  for (int i = 0; i < kEnergyCharts; ++i) {
    PlotSpec& p = charts[static_cast<std::size_t>(i)];
    if (p.series.empty()) continue;
    const auto e = static_cast<EnergyChart>(i);
    p.title = case_name + ": " + energy_chart_title(e);
    p.x_label = "time";
    p.x_unit = "s";
    p.y_label = e == EnergyChart::error ? "energy error" : "energy";
    p.y_unit = e == EnergyChart::error ? "%" : "J";
    out.emplace_back(std::string("energy_") + energy_chart_key(e), std::move(p));
  }
}

PlotSpec time_plot(const std::string& title, const std::string& quantity, const char* unit) {
  PlotSpec p{title, "time", quantity, {}};
  p.x_unit = "s";
  p.y_unit = unit;
  return p;
}

} // namespace

std::vector<std::pair<std::string, PlotSpec>>
run_plots(const History& h, const io::RunInfo& info, const std::filesystem::path& reference_csv) {
  std::vector<std::pair<std::string, PlotSpec>> out;
  const HistoryColumn* time = h.find("time");
  if (time) {
    PlotSpec force = time_plot(info.case_name + ": force", "force", "N");
    for (const char* name : {"wall_force", "contact_force"})
      if (const auto* c = h.find(name))
        force.series.push_back(column_series(h, *time, *c, 1.0, 1.0, force.series.size()));
    if (!force.series.empty()) out.emplace_back("force", std::move(force));

    PlotSpec reactions = time_plot(info.case_name + ": boundary reactions", "reaction", "N");
    for (const auto& c : h.columns())
      if (c.name.starts_with("reaction_")) {
        reactions.series.push_back(column_series(h, *time, c, 1.0, 1.0, reactions.series.size()));
        reactions.series.back().label = c.name.substr(9);
      }
    if (!reactions.series.empty()) out.emplace_back("reactions", std::move(reactions));
    energy_plots(h, *time, info.case_name, out);
  }
  const HistoryColumn *tn = h.find("t_N"), *pn = h.find("P_N");
  if (tn && pn) {
    PlotSpec p{
        info.case_name + ": centre pressure", "t_N = t V0 / l", "P_N = p / (0.5 rho0 V0^2)", {}};
    Series s = column_series(h, *tn, *pn, 1.0, 1.0, 0);
    s.label = "P_N (this run)";
    p.series.push_back(std::move(s));
    if (auto ref = wilbeck_points(reference_csv, info.velocity_m_s)) p.series.push_back(*ref);
    out.emplace_back("pressure_normalized", std::move(p));
  }
  return out;
}

std::vector<std::pair<std::string, PlotSpec>>
compare_plots(const std::vector<LabelledHistory>& runs) {
  PlotSpec force = time_plot("contact force", "force", "N");
  PlotSpec reactions = time_plot("boundary reactions", "reaction", "N");
  for (const auto& [label, h] : runs) {
    const HistoryColumn* time = h.find("time");
    if (!time) continue;
    const HistoryColumn* f = h.find("contact_force");
    if (!f) f = h.find("wall_force");
    if (f) {
      force.series.push_back(column_series(h, *time, *f, 1.0, 1.0, force.series.size()));
      force.series.back().label = label;
    }
    for (const auto& c : h.columns()) {
      if (!c.name.starts_with("reaction_") || c.name == "reaction_edge_all") continue;
      reactions.series.push_back(column_series(h, *time, c, 1.0, 1.0, reactions.series.size()));
      reactions.series.back().label = label + ": " + c.name.substr(9);
    }
  }
  std::vector<std::pair<std::string, PlotSpec>> out;
  if (!force.series.empty()) out.emplace_back("compare_force", std::move(force));
  if (!reactions.series.empty()) out.emplace_back("compare_reactions", std::move(reactions));
  return out;
}

} // namespace si::render
