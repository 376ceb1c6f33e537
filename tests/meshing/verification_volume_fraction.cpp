// Mesh-size study of the projectile volume: the faceting deficit of the tet mesh falls at second
// order in the tet size, and the sampled grid integral follows it to the 0.1 % level.
#include "meshing/projectile.hpp"
#include "support_meshing.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

namespace {

using namespace si::meshing::test;
constexpr double pi = std::numbers::pi;

TEST(VolumeFractionVerification, FacetingDeficitIsSecondOrderInTetSize) {
  si::ProjectileConfig p;
  const double exact = pi * 0.035 * 0.035 * 0.127;
  const double h = p.diameter_m / 14; // 14 cells per diameter
  const auto g = grid_around(p, h);
  double prev_deficit = 0, prev_size = 0;
  for (double size : {2 * h, h, 0.5 * h}) {
    const auto& m = projectile_mesh(size);
    const double deficit = 1 - si::meshing::mesh_volume(m) / exact;
    const double v8 = grid_integral(si::meshing::cell_volume_fractions(m, g, 8), g);
    std::printf("tets %.2f mm: deficit %.3e, integral(8^3)/(pi r^2 l) - 1 = %+.3e\n", 1e3 * size,
                deficit, v8 / exact - 1);
    EXPECT_GT(deficit, 0.0);
    if (prev_size > 0) {
      const double order = std::log(prev_deficit / deficit) / std::log(prev_size / size);
      std::printf("  observed order %.2f\n", order);
      EXPECT_NEAR(order, 2.0, 0.25);
    }
    if (size <= h) {
      EXPECT_NEAR(v8 / exact, 1.0, size < h ? 1e-3 : 5e-3);
    }
    prev_deficit = deficit;
    prev_size = size;
  }
}

} // namespace
