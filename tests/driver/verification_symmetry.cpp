// Quarter-symmetry and full models of the coarse rigid-plate case agree within 2 % on peak,
// plateau and impulse (the full model's probe is the mean of the 4 cells around the axis).
#include "driver/run.hpp"
#include "io/case/case_file.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

TEST(Symmetry, QuarterAndFullModelsAgree) {
  si::Case c = si::io::load_case(std::string(SI_RESOURCE_DIR) + "/cases/wilbeck_117_coarse.toml");
  si::driver::SimulateOptions opt;
  opt.use_mesh = false;
  opt.end_time_s = 1.3 * c.projectile.length_m / c.projectile.velocity_m_s;
  si::RunObserver obs;
  si::driver::RigidPlateMetrics m[2];
  const si::Symmetry sym[2] = {si::Symmetry::quarter, si::Symmetry::none};
  for (int i = 0; i < 2; ++i) {
    c.euler.symmetry = sym[i];
    const auto r = si::driver::simulate(c, obs, opt);
    m[i] = si::driver::rigid_plate_metrics(r.history);
    std::printf("%s: peak P_N %.3f, plateau %.4f, impulse/mV0 %.4f\n", i ? "full" : "quarter",
                m[i].peak_P_N, m[i].plateau_P_N, m[i].impulse_ratio);
  }
  EXPECT_NEAR(m[1].peak_P_N, m[0].peak_P_N, 0.02 * m[0].peak_P_N);
  EXPECT_NEAR(m[1].plateau_P_N, m[0].plateau_P_N, 0.02 * m[0].plateau_P_N);
  EXPECT_NEAR(m[1].impulse_ratio, m[0].impulse_ratio, 0.02 * m[0].impulse_ratio);
}
