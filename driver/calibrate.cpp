#include "driver/calibrate.hpp"

#include "core/error.hpp"
#include "euler/eos.hpp"
#include "io/results/history_io.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace si::driver {

namespace {

struct Quiet : RunObserver {};

struct Eval {
  std::vector<RigidPlateMetrics> m;
  std::vector<History> h;
  double objective = 0;
};

} // namespace

std::vector<CalibrationTarget> read_calibration_targets(const std::filesystem::path& csv,
                                                        double porosity, double plateau) {
  const History ref = io::read_history_csv(csv); // InputError with file and line
  const char* names[3] = {"V0_m_s", "porosity", "P_N_peak"};
  const HistoryColumn* col[3];
  for (int k = 0; k < 3; ++k)
    if (!(col[k] = ref.find(names[k])))
      throw InputError(csv.string(), 1, names[k], "expected wilbeck-theory.csv columns");
  std::vector<CalibrationTarget> t;
  for (std::size_t i = 0; i < ref.rows(); ++i)
    if (std::abs(col[1]->values[i] - porosity) < 1e-9)
      t.push_back({col[0]->values[i], col[2]->values[i], plateau});
  if (t.empty()) throw InputError(csv.string(), 0, "porosity", "no row with that porosity");
  return t;
}

std::pair<std::vector<double>, double>
nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
            int max_evals) {
  const std::size_t n = x0.size();
  std::vector<std::vector<double>> sx(n + 1, x0);
  for (std::size_t i = 0; i < n; ++i) sx[i + 1][i] *= 1.06;
  std::vector<double> fx(n + 1);
  int evals = 0;
  auto eval = [&](const std::vector<double>& x) {
    ++evals;
    return f(x);
  };
  for (std::size_t i = 0; i <= n; ++i) fx[i] = eval(sx[i]);
  while (evals < max_evals) {
    std::vector<std::size_t> idx(n + 1);
    for (std::size_t i = 0; i <= n; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return fx[a] < fx[b]; });
    const std::size_t best = idx[0], worst = idx[n], second = idx[n - 1];
    std::vector<double> cen(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) cen[j] += sx[idx[i]][j] / n;
    auto along = [&](double t) {
      std::vector<double> p(n);
      for (std::size_t j = 0; j < n; ++j) p[j] = cen[j] + t * (sx[worst][j] - cen[j]);
      return p;
    };
    const auto xr = along(-1.0);
    const double fr = eval(xr);
    if (fr < fx[best]) {
      const auto xe = along(-2.0);
      const double fe = eval(xe);
      if (fe < fr)
        sx[worst] = xe, fx[worst] = fe;
      else
        sx[worst] = xr, fx[worst] = fr;
    } else if (fr < fx[second]) {
      sx[worst] = xr, fx[worst] = fr;
    } else {
      const auto xc = along(0.5);
      const double fc = eval(xc);
      if (fc < fx[worst]) {
        sx[worst] = xc, fx[worst] = fc;
      } else {
        for (std::size_t i = 1; i <= n; ++i) {
          for (std::size_t j = 0; j < n; ++j)
            sx[idx[i]][j] = sx[best][j] + 0.5 * (sx[idx[i]][j] - sx[best][j]);
          fx[idx[i]] = eval(sx[idx[i]]);
        }
      }
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  return {sx[best], fx[best]};
}

CalibrationResult calibrate_eos(const CalibrationOptions& opt) {
  const Case& base = opt.base;
  const double rho0 = base.projectile.density_kg_m3;
  // Parameters: (c0, k) or (C1, C2, C3) in GPa.
  auto coeffs = [&](const std::vector<double>& x) {
    if (!opt.free_c) return euler::hugoniot_polynomial(rho0, x[0], x[1]);
    std::array<double, 7> c{0, x[0] * 1e9, x[1] * 1e9, x[2] * 1e9, 0, 0, 0};
    return c;
  };
  auto evaluate = [&](const std::vector<double>& x, bool keep) {
    Eval ev;
    const auto c = coeffs(x);
    if (c[1] <= 0) {
      ev.objective = 1e9;
      return ev;
    }
    for (const auto& t : opt.targets) {
      Case cs = base;
      cs.projectile.velocity_m_s = t.v;
      cs.projectile.resolved.eos.kind = EosKind::linear_polynomial;
      cs.projectile.resolved.eos.polynomial.c = c;
      SimulateOptions so;
      so.use_mesh = false;
      so.end_time_s = opt.end_tn * cs.projectile.length_m / t.v;
      Quiet q;
      RunResult r = simulate(cs, q, so);
      const auto m = rigid_plate_metrics(r.history);
      ev.objective +=
          std::pow(m.peak_P_N / t.peak - 1, 2) + std::pow(m.plateau_P_N / t.plateau - 1, 2);
      ev.m.push_back(m);
      if (keep) ev.h.push_back(std::move(r.history));
    }
    return ev;
  };
  std::vector<double> x0 =
      opt.free_c ? std::vector<double>{0.184, 1.18, 5.0} : std::vector<double>{440.0, 3.7};
  // Start from the case's current constants (a re-calibration after a solver change).
  if (const auto& pc = base.projectile.resolved.eos.polynomial.c; pc[1] > 0) {
    if (opt.free_c)
      x0 = {pc[1] / 1e9, pc[2] / 1e9, pc[3] / 1e9};
    else
      x0 = {std::sqrt(pc[1] / rho0), 0.5 * (pc[2] / pc[1] + 1.0)};
  }
  int evals = 0;
  const auto [xb, fb] = nelder_mead(
      [&](const std::vector<double>& x) {
        const double v = evaluate(x, false).objective;
        if (opt.on_eval) opt.on_eval(++evals, x, v);
        return v;
      },
      x0, opt.max_evals);
  Eval ev = evaluate(xb, true);
  CalibrationResult r;
  r.x = xb;
  r.c = coeffs(xb);
  r.objective = fb;
  r.metrics = std::move(ev.m);
  r.histories = std::move(ev.h);
  return r;
}

std::string calibration_table(const std::vector<CalibrationTarget>& targets,
                              const std::vector<RigidPlateMetrics>& metrics) {
  std::string table = "| V0 m/s | peak P_N sim | target | error | plateau P_N sim | target | "
                      "error |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < targets.size() && i < metrics.size(); ++i) {
    const auto& t = targets[i];
    const auto& m = metrics[i];
    table += fmt::format("| {:.0f} | {:.2f} | {:.2f} | {:+.1f} % | {:.3f} | {:.2f} | {:+.1f} % |\n",
                         t.v, m.peak_P_N, t.peak, 100 * (m.peak_P_N / t.peak - 1), m.plateau_P_N,
                         t.plateau, 100 * (m.plateau_P_N / t.plateau - 1));
  }
  return table;
}

} // namespace si::driver
