// softimpact calibrate: fits the gelatin's polynomial EOS so that the simulated centre pressure
// of Wilbeck's rigid-plate test matches the peak and plateau targets at 100-250 m/s with ONE
// constant set (docs/validation.md). Each evaluation runs the five cases (analytic initial
// fractions, end at t_N = 0.8). Writes the material file read by every case that uses it.
#include "commands.hpp"
#include "core/error.hpp"
#include "driver/calibrate.hpp"
#include "euler/eos.hpp"
#include "io/case/case_file.hpp"
#include "io/case/data_dir.hpp"
#include "io/case/file_util.hpp"
#include "io/case/material_file.hpp"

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
    driver::CalibrationOptions opt;
    opt.base = io::load_case(base_case);
    if (cell > 0) opt.base.euler.cell_size_m = cell;
    opt.targets = driver::read_calibration_targets(
        targets_csv.empty() ? io::data_dir() / "reference" / "wilbeck-theory.csv"
                            : fs::path(targets_csv),
        porosity, plateau);
    opt.free_c = free_c;
    opt.max_evals = max_evals;
    opt.end_tn = end_tn;
    opt.on_eval = [](int n, const std::vector<double>& x, double v) {
      fmt::print("  eval {:2d}: {} -> objective {:.5f}\n", n,
                 free_c ? fmt::format("C1..C3 = {:.4f} {:.4f} {:.4f} GPa", x[0], x[1], x[2])
                        : fmt::format("c0 = {:.2f} m/s, k = {:.4f}", x[0], x[1]),
                 v);
      std::fflush(stdout);
    };
    const Case& base = opt.base;
    fmt::print("calibrating {} on {:.1f} mm cells against {} velocities\n", base.name,
               base.euler.cell_size_m * 1e3, opt.targets.size());
    const driver::CalibrationResult res = driver::calibrate_eos(opt);
    const auto& c = res.c;
    const std::string table = driver::calibration_table(opt.targets, res.metrics);
    fmt::print("best: C1 = {:.5g} Pa, C2 = {:.5g} Pa, C3 = {:.5g} Pa (objective {:.5f})\n{}", c[1],
               c[2], c[3], res.objective, table);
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
                            res.x[0], res.x[1]);
    header += "Fit (simulated vs target):\n" + table;
    io::write_null_material(out_file, mat, header);
    fmt::print("wrote {}\n", out_file);
    if (report_dir.empty()) return;
    fs::create_directories(report_dir);
    io::write_file_atomic(fs::path(report_dir) / "calibration_fit.md", table);
    for (std::size_t i = 0; i < opt.targets.size(); ++i) {
      std::string csv = "t_N,P_N,F_N\n";
      const auto& h = res.histories[i];
      const auto *tn = h.find("t_N"), *pn = h.find("P_N"), *fn = h.find("F_N");
      for (std::size_t r = 0; r < h.rows(); ++r)
        csv += fmt::format("{:.5f},{:.4f},{:.4f}\n", tn->values[r], pn->values[r], fn->values[r]);
      io::write_file_atomic(
          fs::path(report_dir) / fmt::format("calib_PN_{:.0f}.csv", opt.targets[i].v), csv);
    }
  });
}

} // namespace si::cli
