// Wilbeck's rigid-plate tests with the calibrated gelatin (resources/materials/
// gelatin_wilbeck.toml), 100-250 m/s on the calibration mesh (5 mm cells). Asserts the issue's
// targets: impulse within 3 % of m V0, plateau P_N within 10 % of 1, peak P_N within 10 % of the
// 10 % porosity column of wilbeck-theory.csv, load ending near t_N = 1. Writes the P_N(t_N)
// tables to SI_BINARY_DIR/validation_wilbeck/ (docs/validation.md lists the command).
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "io/results/history_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <vector>

namespace {
struct Target {
  int v;
  double peak;
};
/// The 10 % porosity rows of resources/reference/wilbeck-theory.csv: the one copy of the targets.
std::vector<Target> targets() {
  const si::History ref = si::io::read_history_csv(std::filesystem::path(SI_RESOURCE_DIR) /
                                                   "reference" / "wilbeck-theory.csv");
  const auto *v = ref.find("V0_m_s"), *z = ref.find("porosity"), *peak = ref.find("P_N_peak");
  std::vector<Target> t;
  for (std::size_t i = 0; v && z && peak && i < ref.rows(); ++i)
    if (std::abs(z->values[i] - 0.10) < 1e-9)
      t.push_back({static_cast<int>(std::lround(v->values[i])), peak->values[i]});
  return t;
}
} // namespace

class Wilbeck : public ::testing::TestWithParam<Target> {};

TEST_P(Wilbeck, CalibratedModelMatchesTheory) {
  const Target t = GetParam();
  const si::Case c = si::io::load_case(std::string(SI_RESOURCE_DIR) + "/cases/wilbeck_" +
                                       std::to_string(t.v) + ".toml");
  si::driver::SimulateOptions opt;
  opt.use_mesh = false; // as the calibration (analytic 4^3 sub-sampling of the cylinder)
  si::RunObserver obs;
  const auto r = si::driver::simulate(c, obs, opt);
  const auto m = si::driver::rigid_plate_metrics(r.history);
  const auto& S = r.summary;
  // Where m V0 (the model's mass) went: plate, gelatin still moving, out of the grid.
  std::printf("V0 = %d m/s: momentum of m V0: plate %.4f, gelatin %.4f, outflow %.4f, balance "
              "error %.1e\n",
              t.v, S.momentum_walls_ratio, S.momentum_gelatin_ratio, S.momentum_outflow_ratio,
              S.momentum_balance_rel.value_or(std::nan("")));
  std::printf("V0 = %d m/s: peak P_N %.2f (target %.2f, %+.1f %%), plateau %.3f, impulse/mV0 "
              "%.4f, load end t_N %.2f, energy error %.1e, %lld cycles, %.1f s\n",
              t.v, m.peak_P_N, t.peak, 100 * (m.peak_P_N / t.peak - 1), m.plateau_P_N,
              m.impulse_ratio, m.load_end_t_N, m.energy_error_rel, r.cycles, r.wall_s);
  const std::filesystem::path dir = std::filesystem::path(SI_BINARY_DIR) / "validation_wilbeck";
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / ("PN_" + std::to_string(t.v) + ".csv"));
  out << "t_N,P_N,F_N,impulse_N_s\n";
  const auto *tn = r.history.find("t_N"), *pn = r.history.find("P_N"), *fn = r.history.find("F_N"),
             *im = r.history.find("impulse");
  for (std::size_t i = 0; i < r.history.rows(); ++i)
    out << tn->values[i] << ',' << pn->values[i] << ',' << fn->values[i] << ',' << im->values[i]
        << '\n';
  EXPECT_NEAR(m.impulse_ratio, 1.0, 0.03);        // m = rho0 A l (theory)
  EXPECT_NEAR(S.momentum_walls_ratio, 1.0, 0.03); // m = the grid's gelatin mass
  EXPECT_LT(std::abs(S.momentum_balance_rel.value_or(std::nan(""))), 1e-9);
  EXPECT_NEAR(m.plateau_P_N, 1.0, 0.10);
  EXPECT_NEAR(m.peak_P_N, t.peak, 0.10 * t.peak);
  EXPECT_GT(m.load_end_t_N, 0.85);
  EXPECT_LT(m.load_end_t_N, 1.35);
  EXPECT_LT(std::abs(m.energy_error_rel), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Velocities, Wilbeck, ::testing::ValuesIn(targets()),
                         [](const auto& p) { return "V" + std::to_string(p.param.v); });
