#include "render/plots.hpp"

#include "io/results/history_io.hpp"
#include "render/detail.hpp"

#include <cmath>
#include <fmt/core.h>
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

Image render_plot(const PlotSpec& spec, int width, int height) {
  bool any = false;
  for (const auto& s : spec.series) any = any || !s.x.empty();
  if (!any) throw std::invalid_argument("plot '" + spec.title + "' has no data");
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(std::max(12, height / 36));
  chart->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    vtkAxis* axis = chart->GetAxis(a);
    axis->SetTitle(a == vtkAxis::BOTTOM ? spec.x_label : spec.y_label);
    axis->GetTitleProperties()->SetFontSize(std::max(11, height / 45));
    axis->GetLabelProperties()->SetFontSize(std::max(10, height / 52));
  }
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(std::max(10, height / 50));
  for (const auto& s : spec.series) {
    if (s.x.empty() || s.x.size() != s.y.size()) continue;
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> xa, ya;
    xa->SetName(spec.x_label.c_str());
    ya->SetName(s.label.c_str());
    xa->SetNumberOfTuples(static_cast<vtkIdType>(s.x.size()));
    ya->SetNumberOfTuples(static_cast<vtkIdType>(s.y.size()));
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xa->SetValue(static_cast<vtkIdType>(i), s.x[i]);
      ya->SetValue(static_cast<vtkIdType>(i), s.y[i]);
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
  view->GetRenderWindow()->Render();
  return detail::grab(view->GetRenderWindow());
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

std::vector<std::pair<std::string, PlotSpec>>
run_plots(const History& h, const io::RunInfo& info, const std::filesystem::path& reference_csv) {
  std::vector<std::pair<std::string, PlotSpec>> out;
  const HistoryColumn* time = h.find("time");
  if (time) {
    PlotSpec force{info.case_name + ": force", "time (ms)", "force (kN)", {}};
    for (const char* name : {"wall_force", "contact_force"})
      if (const auto* c = h.find(name))
        force.series.push_back(column_series(h, *time, *c, 1e3, 1e-3, force.series.size()));
    if (!force.series.empty()) out.emplace_back("force", std::move(force));

    PlotSpec reactions{info.case_name + ": boundary reactions", "time (ms)", "reaction (kN)", {}};
    PlotSpec energy{info.case_name + ": energy balance", "time (ms)", "energy (J)", {}};
    for (const auto& c : h.columns()) {
      if (c.name.starts_with("reaction_"))
        reactions.series.push_back(column_series(h, *time, c, 1e3, 1e-3, reactions.series.size()));
      if (c.name.starts_with("energy_"))
        energy.series.push_back(column_series(h, *time, c, 1e3, 1.0, energy.series.size()));
    }
    if (!reactions.series.empty()) out.emplace_back("reactions", std::move(reactions));
    if (!energy.series.empty()) out.emplace_back("energy", std::move(energy));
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
  PlotSpec force{"contact force", "time (ms)", "force (kN)", {}};
  PlotSpec reactions{"boundary reactions", "time (ms)", "reaction (kN)", {}};
  for (const auto& [label, h] : runs) {
    const HistoryColumn* time = h.find("time");
    if (!time) continue;
    const HistoryColumn* f = h.find("contact_force");
    if (!f) f = h.find("wall_force");
    if (f) {
      force.series.push_back(column_series(h, *time, *f, 1e3, 1e-3, force.series.size()));
      force.series.back().label = label;
    }
    for (const auto& c : h.columns()) {
      if (!c.name.starts_with("reaction_") || c.name == "reaction_edge_all") continue;
      reactions.series.push_back(column_series(h, *time, c, 1e3, 1e-3, reactions.series.size()));
      reactions.series.back().label = label + ": " + c.name.substr(9);
    }
  }
  std::vector<std::pair<std::string, PlotSpec>> out;
  if (!force.series.empty()) out.emplace_back("compare_force", std::move(force));
  if (!reactions.series.empty()) out.emplace_back("compare_reactions", std::move(reactions));
  return out;
}

} // namespace si::render
