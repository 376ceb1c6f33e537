// Longer shell checks (ctest label validation): finer meshes of verification cases.
#include "support_shell.hpp"

#include <cstdio>
#include <gtest/gtest.h>

TEST(ShellValidation, ClampedPlateUniformPressure40) {
  // w_max = alpha q a^4 / D, alpha = 0.00126 (nu = 0.3), 40 x 40, dynamic relaxation.
  const auto [alpha, hg] = si::shell::test::clamped_plate_pressure_alpha(40);
  std::printf("[clamped plate pressure 40x40] alpha = %.6f (error %.2f %%), hourglass/internal "
              "%.2e\n",
              alpha, 100 * (alpha / 0.00126 - 1), hg);
  EXPECT_NEAR(alpha / 0.00126, 1.0, 0.03);
  EXPECT_LT(hg, 0.05);
}

TEST(ShellValidation, PinchedCylinder32) {
  const auto [w, hg] = si::shell::test::pinched_cylinder(32);
  std::printf("[pinched cylinder 32x32] w = %.5e (ratio %.4f), hourglass/internal %.2e\n", w,
              w / 1.82488e-5, hg);
  EXPECT_NEAR(w / 1.82488e-5, 1.0, 0.02);
  EXPECT_LT(hg, 0.05);
}
