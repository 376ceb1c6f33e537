// softimpact calibrate: fits the gelatin's polynomial EOS so that the simulated centre pressure
// of Wilbeck's rigid-plate test matches the peak and plateau targets at 100-250 m/s with ONE
// constant set (docs/validation.md). Each evaluation runs the five cases (analytic initial
// fractions, end at t_N = 0.8). Writes the material file read by every case that uses it.
#include "commands.hpp"
#include "core/error.hpp"
#include "driver/run_case.hpp"
#include "euler/eos.hpp"
#include "io/case_file.hpp"
#include "io/data_dir.hpp"
#include "io/file_util.hpp"
#include "io/material_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <omp.h>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace si::cli {
namespace {

struct Target {
  double v, peak, plateau;
};

// wilbeck-theory.csv, 10 % porosity column (peak P_N); plateau: incompressible stagnation 1.
std::vector<Target> read_targets(const fs::path& csv, double porosity, double plateau) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string(), 0, "", "cannot read the targets file");
  std::string line;
  std::getline(in, line);
  std::vector<Target> t;
  int ln = 1;
  while (std::getline(in, line)) {
    ++ln;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::atof(cell.c_str()));
    if (v.size() < 6) throw InputError(csv.string(), ln, "", "expected wilbeck-theory.csv columns");
    if (std::abs(v[1] - porosity) < 1e-9) t.push_back({v[0], v[5], plateau});
  }
  if (t.empty()) throw InputError(csv.string(), 0, "porosity", "no row with that porosity");
  return t;
}

struct Quiet : RunObserver {};

struct Eval {
  std::vector<driver::RigidPlateMetrics> m;
  std::vector<History> h;
  double objective = 0;
};

} // namespace

void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate", "fit the gelatin EOS (C1..C3) to Wilbeck's peak and plateau pressures");
  // Defaults resolved when the command runs: the data folder is looked up only then.
  static std::string base_case, out_file;
  static std::string targets_csv, report_dir;
  static double cell = 0, porosity = 0.10, plateau = 1.0, end_tn = 0.8;
  static int max_evals = 24, threads = 0;
  static bool free_c = false;
  cmd->add_option("--case", base_case,
                  "case giving mesh and projectile (velocity is varied; default the shipped "
                  "cases/wilbeck_117.toml)");
  cmd->add_option("-o,--output", out_file,
                  "material file to write (default the shipped materials/gelatin_wilbeck.toml)");
  cmd->add_option(
      "--targets", targets_csv,
      "wilbeck-theory.csv style targets (default: the shipped reference/wilbeck-theory.csv)");
  cmd->add_option("--porosity", porosity, "targets column (0 or 0.10)");
  cmd->add_option("--plateau", plateau, "plateau P_N target (theory: about 1)");
  cmd->add_option("--cell-size", cell, "Euler cell size, m (default: the case's)");
  cmd->add_option("--max-evals", max_evals, "objective evaluations (5 runs each)");
  cmd->add_option("--end-tn", end_tn, "end of each run in t_N");
  cmd->add_option("--report", report_dir, "folder for the fit table and P_N(t_N) CSVs");
  cmd->add_option("--threads", threads, "OpenMP threads");
  cmd->add_flag("--free", free_c,
                "fit C1, C2, C3 freely (default: through c0 and k of a linear "
                "Hugoniot, C1 = rho0 c0^2, C2 = (2k-1) C1, C3 = (k-1)(3k-1) C1)");
  cmd->callback([] {
    if (threads > 0) omp_set_num_threads(threads);
    if (base_case.empty()) base_case = (io::data_dir() / "cases" / "wilbeck_117.toml").string();
    if (out_file.empty())
      out_file = (io::data_dir() / "materials" / "gelatin_wilbeck.toml").string();
    Case base = io::load_case(base_case);
    if (cell > 0) base.euler.cell_size_m = cell;
    const auto targets =
        read_targets(targets_csv.empty() ? io::data_dir() / "reference" / "wilbeck-theory.csv"
                                         : fs::path(targets_csv),
                     porosity, plateau);
    const double rho0 = base.projectile.density_kg_m3;
    // Parameters: (c0, k) or (C1, C2, C3) in GPa.
    auto coeffs = [&](const std::vector<double>& x) {
      if (!free_c) return euler::hugoniot_polynomial(rho0, x[0], x[1]);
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
      for (const auto& t : targets) {
        Case cs = base;
        cs.projectile.velocity_m_s = t.v;
        cs.projectile.resolved.eos.kind = EosKind::linear_polynomial;
        cs.projectile.resolved.eos.polynomial.c = c;
        driver::SimulateOptions so;
        so.use_mesh = false;
        so.end_time_s = end_tn * cs.projectile.length_m / t.v;
        Quiet q;
        driver::RunResult r = driver::simulate(cs, q, so);
        const auto m = driver::rigid_plate_metrics(r.history);
        ev.objective +=
            std::pow(m.peak_P_N / t.peak - 1, 2) + std::pow(m.plateau_P_N / t.plateau - 1, 2);
        ev.m.push_back(m);
        if (keep) ev.h.push_back(std::move(r.history));
      }
      return ev;
    };
    // Nelder-Mead on the parameters (a handful of evaluations: each is five runs).
    std::vector<double> x0 =
        free_c ? std::vector<double>{0.184, 1.18, 5.0} : std::vector<double>{440.0, 3.7};
    const Case probe = base;
    // Start from the case's current constants (a re-calibration after a solver change).
    if (const auto& pc = probe.projectile.resolved.eos.polynomial.c; pc[1] > 0) {
      if (free_c)
        x0 = {pc[1] / 1e9, pc[2] / 1e9, pc[3] / 1e9};
      else
        x0 = {std::sqrt(pc[1] / rho0), 0.5 * (pc[2] / pc[1] + 1.0)};
    }
    const std::size_t n = x0.size();
    std::vector<std::vector<double>> sx(n + 1, x0);
    for (std::size_t i = 0; i < n; ++i) sx[i + 1][i] *= 1.06;
    std::vector<double> fx(n + 1);
    int evals = 0;
    auto f = [&](const std::vector<double>& x) {
      const double v = evaluate(x, false).objective;
      ++evals;
      fmt::print("  eval {:2d}: {} -> objective {:.5f}\n", evals,
                 free_c ? fmt::format("C1..C3 = {:.4f} {:.4f} {:.4f} GPa", x[0], x[1], x[2])
                        : fmt::format("c0 = {:.2f} m/s, k = {:.4f}", x[0], x[1]),
                 v);
      std::fflush(stdout);
      return v;
    };
    fmt::print("calibrating {} on {:.1f} mm cells against {} velocities\n", base.name,
               base.euler.cell_size_m * 1e3, targets.size());
    for (std::size_t i = 0; i <= n; ++i) fx[i] = f(sx[i]);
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
      const double fr = f(xr);
      if (fr < fx[best]) {
        const auto xe = along(-2.0);
        const double fe = f(xe);
        if (fe < fr)
          sx[worst] = xe, fx[worst] = fe;
        else
          sx[worst] = xr, fx[worst] = fr;
      } else if (fr < fx[second]) {
        sx[worst] = xr, fx[worst] = fr;
      } else {
        const auto xc = along(0.5);
        const double fc = f(xc);
        if (fc < fx[worst]) {
          sx[worst] = xc, fx[worst] = fc;
        } else {
          for (std::size_t i = 1; i <= n; ++i) {
            for (std::size_t j = 0; j < n; ++j)
              sx[idx[i]][j] = sx[best][j] + 0.5 * (sx[idx[i]][j] - sx[best][j]);
            fx[idx[i]] = f(sx[idx[i]]);
          }
        }
      }
    }
    const std::size_t best =
        static_cast<std::size_t>(std::min_element(fx.begin(), fx.end()) - fx.begin());
    const auto xb = sx[best];
    const Eval ev = evaluate(xb, true);
    const auto c = coeffs(xb);
    // Fit table.
    std::string table = "| V0 m/s | peak P_N sim | target | error | plateau P_N sim | target | "
                        "error |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const auto& t = targets[i];
      const auto& m = ev.m[i];
      table +=
          fmt::format("| {:.0f} | {:.2f} | {:.2f} | {:+.1f} % | {:.3f} | {:.2f} | {:+.1f} % |\n",
                      t.v, m.peak_P_N, t.peak, 100 * (m.peak_P_N / t.peak - 1), m.plateau_P_N,
                      t.plateau, 100 * (m.plateau_P_N / t.plateau - 1));
    }
    fmt::print("best: C1 = {:.5g} Pa, C2 = {:.5g} Pa, C3 = {:.5g} Pa (objective {:.5f})\n{}", c[1],
               c[2], c[3], fx[best], table);
    NullMaterial mat = base.projectile.resolved;
    mat.name = fs::path(out_file).stem().string();
    mat.eos.kind = EosKind::linear_polynomial;
    mat.eos.polynomial.c = c;
    std::string header = fmt::format(
        "Gelatin with 10 % porosity for Wilbeck's rigid-plate tests, CALIBRATED by `softimpact "
        "calibrate`\non {:.1f} mm Euler cells (keep the same cell size in every case that uses "
        "it), against the\npeak and plateau P_N targets of wilbeck-theory.csv (porosity {:.2f}) "
        "at 100-250 m/s.\n",
        base.euler.cell_size_m * 1e3, porosity);
    if (!free_c)
      header += fmt::format("Fitted through a linear Hugoniot: c0 = {:.2f} m/s, k = {:.4f}.\n",
                            xb[0], xb[1]);
    header += "Fit (simulated vs target):\n" + table;
    io::write_null_material(out_file, mat, header);
    fmt::print("wrote {}\n", out_file);
    if (!report_dir.empty()) {
      fs::create_directories(report_dir);
      io::write_file_atomic(fs::path(report_dir) / "calibration_fit.md", table);
      for (std::size_t i = 0; i < targets.size(); ++i) {
        std::string csv = "t_N,P_N,F_N\n";
        const auto& h = ev.h[i];
        const auto *tn = h.find("t_N"), *pn = h.find("P_N"), *fn = h.find("F_N");
        for (std::size_t r = 0; r < h.rows(); ++r)
          csv += fmt::format("{:.5f},{:.4f},{:.4f}\n", tn->values[r], pn->values[r], fn->values[r]);
        io::write_file_atomic(
            fs::path(report_dir) / fmt::format("calib_PN_{:.0f}.csv", targets[i].v), csv);
      }
    }
  });
}

} // namespace si::cli
