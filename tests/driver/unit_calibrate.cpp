// The calibration's parts that run in seconds: the optimiser on a function with a known minimum,
// and the targets table (the shipped one, and a malformed one named by file and line).
#include "core/error.hpp"
#include "driver/calibrate.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace fs = std::filesystem;

TEST(Calibrate, NelderMeadFindsTheMinimumOfAQuadraticValley) {
  int calls = 0;
  const auto f = [&](const std::vector<double>& x) {
    ++calls;
    return std::pow(x[0] - 440.0, 2) / 100.0 + 50.0 * std::pow(x[1] - 3.2, 2);
  };
  const auto [x, fx] = si::driver::nelder_mead(f, {470.0, 3.7}, 200);
  EXPECT_NEAR(x[0], 440.0, 0.5);
  EXPECT_NEAR(x[1], 3.2, 0.01);
  EXPECT_LT(fx, 1e-2);
  EXPECT_GE(calls, 200);
  EXPECT_LE(calls, 200 + 3); // the last iteration may pass the budget by its shrink step
}

TEST(Calibrate, TargetsComeFromTheShippedTable) {
  const auto t = si::driver::read_calibration_targets(
      fs::path(SI_RESOURCE_DIR) / "reference" / "wilbeck-theory.csv", 0.10, 1.0);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[1].v, 117.0);
  EXPECT_EQ(t[1].peak, 15.14);
  EXPECT_EQ(t[1].plateau, 1.0);
  const fs::path bad = fs::path(SI_BINARY_DIR) / "test_tmp" / "bad_targets.csv";
  fs::create_directories(bad.parent_path());
  std::ofstream(bad) << "V0_m_s,porosity,rho0_kg_m3,P_H_MPa,Us_m_s,P_N_peak\n100,0.10,950\n";
  try {
    (void)si::driver::read_calibration_targets(bad, 0.10, 1.0);
    FAIL() << "a short row was accepted";
  } catch (const si::InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}
