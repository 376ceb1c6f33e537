// EOS values (verification.md, "linear polynomial EOS"): card values at given mu, the tension
// rule, the ideal gas, the Hugoniot-derived constants, Gruneisen, the cutoff.
#include "euler/eos.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace si::euler;

namespace {
MaterialModel poly(std::array<double, 7> c, double rho0 = 1000.0) {
  MaterialModel m;
  m.kind = MaterialKind::polynomial;
  m.rho0_kg_m3 = rho0;
  m.c = c;
  m.pressure_cutoff_Pa = -1e30;
  return m;
}
} // namespace

TEST(Eos, PolynomialReproducesCardValues) {
  const MaterialModel m = poly({1e5, 2e9, 3e9, 4e9, 0.5, 0.25, 0.125});
  const double rho0 = 1000, e = 200.0, E = rho0 * e;
  for (double mu : {0.0, 0.05, 0.2}) {
    const double p = 1e5 + 2e9 * mu + 3e9 * mu * mu + 4e9 * mu * mu * mu +
                     (0.5 + 0.25 * mu + 0.125 * mu * mu) * E;
    EXPECT_NEAR(eos_pressure_raw(m, rho0 * (1 + mu), e), p, 1e-9 * std::abs(p));
  }
}

TEST(Eos, TensionDropsQuadraticTermsUnlessAsked) {
  MaterialModel m = poly({0, 2e9, 3e9, 4e9, 0.5, 0.25, 0.125});
  const double rho0 = 1000, e = 100.0, E = rho0 * e, mu = -0.1;
  const double p_drop = 2e9 * mu + 4e9 * mu * mu * mu + (0.5 + 0.25 * mu) * E;
  EXPECT_NEAR(eos_pressure_raw(m, rho0 * (1 + mu), e), p_drop, 1e-6 * std::abs(p_drop));
  m.tension_quadratic = true;
  const double p_keep = p_drop + 3e9 * mu * mu + 0.125 * mu * mu * E;
  EXPECT_NEAR(eos_pressure_raw(m, rho0 * (1 + mu), e), p_keep, 1e-6 * std::abs(p_keep));
}

TEST(Eos, IdealGasThroughPolynomial) {
  const MaterialModel g = ideal_gas("air", 1.4, 1.0);
  for (double rho : {0.125, 1.0, 3.0})
    for (double e : {2.0, 2.5}) {
      const EosState s = eos_evaluate(g, rho, e);
      EXPECT_NEAR(s.p, 0.4 * rho * e, 1e-14);
      EXPECT_NEAR(s.c2, 1.4 * 0.4 * e, 1e-12);
    }
  // Any reference density gives the same gas.
  EXPECT_NEAR(eos_pressure_raw(ideal_gas("air", 1.4, 7.0), 0.5, 3.0), 0.4 * 0.5 * 3.0, 1e-14);
}

TEST(Eos, HugoniotConstantsAndThirdOrderAccuracy) {
  const auto c = hugoniot_polynomial(950, 1483, 2.0);
  EXPECT_NEAR(c[1], 2.089e9, 0.001e9); // soft-impact-theory.md
  EXPECT_NEAR(c[2], 6.268e9, 0.002e9);
  EXPECT_NEAR(c[3], 10.45e9, 0.01e9);
  // On the Hugoniot (mu from mass balance) P should be rho0 Us up to O(mu^4).
  const MaterialModel m = poly(c, 950);
  for (double up : {50.0, 117.0, 250.0}) {
    const double us = 1483 + 2.0 * up;
    const double rho = 950 * us / (us - up);
    const double mu = rho / 950 - 1;
    const double ph = 950 * us * up;
    // The remainder is the mu^4 term of the exact Hugoniot, (k-1)^2 (4k-1) C1 mu^4 = 7 C1 mu^4.
    const double rem = (ph - eos_pressure_raw(m, rho, 0.0)) / (c[1] * mu * mu * mu * mu);
    EXPECT_GT(rem, 6.0) << "up " << up;
    EXPECT_LT(rem, 9.5) << "up " << up;
  }
}

TEST(Eos, GruneisenAndCutoff) {
  MaterialModel m;
  m.kind = MaterialKind::gruneisen;
  m.rho0_kg_m3 = 1000;
  m.gruneisen.c_m_s = 1500;
  m.gruneisen.s1 = 2.0;
  m.gruneisen.gamma0 = 0.0;
  // Expansion: linear, rho0 c^2 mu; compression with gamma0 = 0: rho0 c^2 mu / (1-(s1-1)mu)^2.
  EXPECT_NEAR(eos_pressure_raw(m, 990, 0), 1000 * 1500.0 * 1500 * -0.01, 1e-3);
  const double mu = 0.05;
  EXPECT_NEAR(eos_pressure_raw(m, 1050, 0),
              1000 * 1500.0 * 1500 * mu * (1 + mu) / std::pow(1 - mu, 2), 1.0);
  m.pressure_cutoff_Pa = -1e5;
  EXPECT_DOUBLE_EQ(eos_evaluate(m, 900, 0).p, -1e5);
  EXPECT_GT(eos_evaluate(m, 900, 0).c2, 0.0);
  EXPECT_DOUBLE_EQ(eos_evaluate(void_material(), 1.0, 1.0).p, 0.0);
}
