// Sod shock tube (verification.md): ideal gas through the polynomial EOS, against the exact
// Riemann solution; the L1 density error must fall at the expected order over 3 resolutions.
#include "support_euler.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace si::euler;
using namespace si::euler::test;

TEST(Sod, ExactSolverMatchesReferenceValues) {
  const ExactRiemann ex({1, 0, 1}, {0.125, 0, 0.1}, 1.4);
  EXPECT_NEAR(ex.p_star(), 0.30313, 1e-5);
  EXPECT_NEAR(ex.u_star(), 0.92745, 1e-5);
  EXPECT_NEAR(ex.sample(0.0).rho, 0.42632, 1e-5);
  EXPECT_NEAR(ex.sample(1.5).rho, 0.26557, 1e-5);
}

TEST(Sod, L1ErrorConvergesAtFirstOrder) {
  const Primitive left{1, 0, 1}, right{0.125, 0, 0.1};
  const ExactRiemann ex(left, right, 1.4);
  const double t = 0.2;
  double err[3];
  const int ns[3] = {100, 200, 400};
  for (int r = 0; r < 3; ++r) {
    EulerSolver s = make_shock_tube(ns[r], left, right, 0.5, 1.4);
    const double m0 = s.total_mass(0);
    run_to(s, t);
    err[r] = sod_l1_density(s, ex, 0.5, t);
    double ep = 0, eu = 0;
    const double h = 1.0 / ns[r];
    for (int i = 0; i < ns[r]; ++i) {
      const Primitive w = ex.sample(((i + 0.5) * h - 0.5) / t);
      ep += std::abs(s.pressure()[i] - w.p) * h;
      const double uc =
          0.5 * (s.velocity(0)[s.node_index(i, 0, 0)] + s.velocity(0)[s.node_index(i + 1, 0, 0)]);
      eu += std::abs(uc - w.u) * h;
      if (ns[r] == 400 && i % 8 == 0)
        std::printf("x=%.4f rho=%.4f ex=%.4f p=%.4f ex=%.4f\n", (i + 0.5) * h,
                    s.mass(0)[i] / s.cell_volume(), w.rho, s.pressure()[i], w.p);
    }
    std::printf("  L1(p)=%.4e L1(u)=%.4e\n", ep, eu);
    EXPECT_NEAR(s.total_mass(0), m0, 1e-13 * m0);
    std::printf("Sod n=%d L1(rho)=%.5e cycles=%lld\n", ns[r], err[r], s.cycle());
  }
  const double o1 = std::log2(err[0] / err[1]), o2 = std::log2(err[1] / err[2]);
  std::printf("Sod observed orders %.3f %.3f\n", o1, o2);
  // Discontinuous solution: at best first order in L1 at the shock, the contact lowers it.
  EXPECT_GT(o1, 0.6);
  EXPECT_GT(o2, 0.6);
  EXPECT_LT(err[2], 0.01);
}
