// Coarse coupled plate runs (plate_154_coarse.toml at 100 and 250 m/s, 1.4 ms): energy balance to
// 1e-3, and the physics of the two sides of the threshold. At 100 m/s the plate holds (no
// erosion, no hole) and takes most of the projectile's momentum (measured 0.86 m V0); at 250 m/s
// it is perforated (measured 8 eroded elements of 30 mm with the nonlocal card: at least the
// 2 x 2 the 70 mm projectile needs, at most 40) and takes little of it (measured 0.38 m V0)
// because the gelatin goes through. (With the nonlocal card the 30 mm shells, larger than its
// 12 mm disk, hold at 200 m/s: the coarse threshold is 200-250 m/s, docs/threshold.md.)
// Prints the observables for the report.
// Set SI_COUPLED_VELOCITIES="100,154,200" to choose velocities; SI_COUPLED_ELEMENTS (per side),
// SI_COUPLED_CELL_M (Euler cell) and SI_COUPLED_DT_SAFETY override the case (resolution study),
// SI_COUPLED_VF_THRESHOLD the coupling's volume-fraction threshold, SI_COUPLED_CASE replaces the
// case (file under resources/cases; the resolution overrides do not apply to it).
#include "driver/run.hpp"
#include "io/case/case_file.hpp"
#include "io/results/history_io.hpp"

#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <sstream>
#include <variant>

namespace si::driver {
namespace {

TEST(CoupledPlate, CoarsePlateAtTwoVelocities) {
  std::vector<double> vs{100, 250};
  if (const char* env = std::getenv("SI_COUPLED_VELOCITIES")) {
    vs.clear();
    std::stringstream ss(env);
    std::string tok;
    while (std::getline(ss, tok, ',')) vs.push_back(std::stod(tok));
  }
  for (double v : vs) {
    Case c = io::load_case(std::string(SI_SOURCE_DIR) + "/resources/cases/plate_154_coarse.toml");
    c.projectile.velocity_m_s = v;
    c.name = "plate_coarse_" + std::to_string(static_cast<int>(v));
    c.euler.symmetry = Symmetry::none;
    if (const char* e = std::getenv("SI_COUPLED_ELEMENTS")) {
      c.target.elements_per_side = std::stoi(e);
      c.name += "_e" + std::string(e);
    }
    if (const char* h = std::getenv("SI_COUPLED_CELL_M")) {
      c.euler.cell_size_m = std::stod(h);
      c.name += "_h" + std::string(h);
    }
    if (const char* f = std::getenv("SI_COUPLED_DT_SAFETY")) {
      c.run.dt_safety = std::stod(f);
      c.name += "_s" + std::string(f);
    }
    c.output.frames = false;
    CoupledRunOptions opt;
    if (const char* f = std::getenv("SI_COUPLED_VF_THRESHOLD")) {
      c.coupling.vf_threshold = std::stod(f); // the case's [coupling] table
      c.name += "_vf" + std::string(f);
    }
    if (const char* cf = std::getenv("SI_COUPLED_CASE"))
      c = [&] {
        Case o = io::load_case(std::string(SI_SOURCE_DIR) + "/resources/cases/" + cf);
        o.projectile.velocity_m_s = v;
        o.output.frames = false;
        o.name = c.name + "_" + o.name;
        return o;
      }();
    RunObserver obs;
    const auto dir = std::filesystem::path(SI_BINARY_DIR) / "coupled_runs" / c.name;
    const RunResult r = run_coupled_case(c, dir, obs, opt);
    ASSERT_TRUE(r.completed);
    const auto& S = r.summary;
    std::printf("V=%g: penetrated=%g eroded=%g beyond=%.4f peakF=%.4g N meanF=%.4g N "
                "impulse=%.4g N s (ratio %.3f) energy_err=%.3e coupling_E=%.4g J E0=%.4g J "
                "cycles=%g wall=%.1f s\n",
                v, static_cast<double>(S.penetrated), static_cast<double>(S.eroded_elements),
                S.penetration_mass_beyond_fraction, S.force_peak_N, S.force_mean_N, S.impulse_N_s,
                S.impulse_ratio_to_mV0, S.energy_error_rel, S.energy_coupling_J, S.energy_initial_J,
                static_cast<double>(S.cycles), r.wall_s);
    EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
    EXPECT_TRUE(std::filesystem::exists(dir / "histories.csv"));
    EXPECT_LT(std::abs(S.energy_error_rel), 1e-3);
    if (std::getenv("SI_COUPLED_VELOCITIES") || std::getenv("SI_COUPLED_ELEMENTS") ||
        std::getenv("SI_COUPLED_CELL_M") || std::getenv("SI_COUPLED_CASE"))
      continue; // a study: the bands below hold for the shipped coarse case only
    const double ratio = S.impulse_ratio_to_mV0;
    if (v == 100) {
      EXPECT_FALSE(S.penetrated);
      EXPECT_EQ(S.eroded_elements, 0);
      EXPECT_LT(S.penetration_mass_through_fraction, 1e-3);
      EXPECT_GT(ratio, 0.75);
      EXPECT_LT(ratio, 1.05);
    } else if (v == 250) {
      EXPECT_TRUE(S.penetrated);
      EXPECT_GE(S.eroded_elements, 4);
      EXPECT_LE(S.eroded_elements, 40);
      EXPECT_GT(S.penetration_mass_through_fraction, 0.5);
      EXPECT_LT(ratio, 0.5);
    }
  }
}

} // namespace
} // namespace si::driver
