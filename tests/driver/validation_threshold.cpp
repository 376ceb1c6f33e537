// Penetration-threshold searches on the coupled targets (label validation: minutes). Default:
// coarse flat plate (plate_154_coarse.toml) between 90 and 260 m/s to 5 m/s. Environment:
//   SI_THRESHOLD_CASE     case file under resources/cases (default plate_154_coarse.toml)
//   SI_THRESHOLD_FROM / SI_THRESHOLD_TO / SI_THRESHOLD_TOL   m/s (default 90 / 260 / 5)
//   SI_THRESHOLD_ELEMENTS elements per side of a plate (resolution study)
//   SI_THRESHOLD_RING     half-ring elements "CIRCxAXIAL" (resolution study)
//   SI_THRESHOLD_CELL_M   Euler cell size, m
// Asserts what the search guarantees on real runs (bracket within the tolerance, every probe
// below it not penetrated and every probe above it penetrated: the outcome is monotone in the
// velocity) and prints the table for docs/threshold.md. The paper's numbers are compared in
// the docs, not asserted: the coarse grid is not the paper's resolution.
#include "driver/threshold.hpp"
#include "io/case/case_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>

namespace si::driver {
namespace {

double env_or(const char* name, double dflt) {
  const char* v = std::getenv(name);
  return v ? std::stod(v) : dflt;
}

TEST(ThresholdValidation, BisectionOnCoupledRuns) {
  const char* cf = std::getenv("SI_THRESHOLD_CASE");
  const std::string file =
      std::string(SI_SOURCE_DIR) + "/resources/cases/" + (cf ? cf : "plate_154_coarse.toml");
  Case c = io::load_case(file);
  c.run.threads = 1;
  c.output.frames = false; // the probes' histories and summaries are kept; frames are large
  if (const int n = static_cast<int>(env_or("SI_THRESHOLD_ELEMENTS", 0)); n > 0)
    c.target.elements_per_side = n, c.name += "_e" + std::to_string(n);
  if (const char* ring = std::getenv("SI_THRESHOLD_RING")) {
    const std::string s(ring);
    c.target.circumferential_elements = std::stoi(s.substr(0, s.find('x')));
    c.target.axial_elements = std::stoi(s.substr(s.find('x') + 1));
    c.name += "_r" + s;
  }
  if (const double h = env_or("SI_THRESHOLD_CELL_M", 0); h > 0)
    c.euler.cell_size_m = h, c.name += "_h" + std::to_string(static_cast<int>(h * 1e4 + 0.5));
  const double lo = env_or("SI_THRESHOLD_FROM", 90), hi = env_or("SI_THRESHOLD_TO", 260),
               tol = env_or("SI_THRESHOLD_TOL", 5);
  RunObserver obs;
  const auto dir = std::filesystem::path(SI_BINARY_DIR) / "threshold_runs" / c.name;
  const ThresholdResult r = find_threshold(c, lo, hi, tol, dir, obs);
  ASSERT_TRUE(r.converged);
  EXPECT_LE(r.penetrated_m_s - r.not_penetrated_m_s, tol);
  std::printf("%s: threshold between %.3f and %.3f m/s\n", c.name.c_str(), r.not_penetrated_m_s,
              r.penetrated_m_s);
  std::printf("%10s %4s %6s %8s %10s %10s %9s %7s\n", "V [m/s]", "pen", "eroded", "beyond",
              "peak F [N]", "mean F [N]", "I [N s]", "wall[s]");
  for (const auto& p : r.probes) {
    std::printf("%10.3f %4d %6lld %8.4f %10.4g %10.4g %9.4g %7.1f\n", p.velocity_m_s,
                p.penetrated ? 1 : 0, p.eroded_elements, p.mass_beyond_fraction, p.peak_force_N,
                p.mean_force_N, p.impulse_N_s, p.run_time_s);
    if (p.velocity_m_s <= r.not_penetrated_m_s) {
      EXPECT_FALSE(p.penetrated) << p.velocity_m_s;
    }
    if (p.velocity_m_s >= r.penetrated_m_s) {
      EXPECT_TRUE(p.penetrated) << p.velocity_m_s;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "threshold.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "threshold.csv"));
}

} // namespace
} // namespace si::driver
