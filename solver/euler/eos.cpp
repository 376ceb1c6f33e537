#include "euler/eos.hpp"

#include <algorithm>
#include <cmath>

namespace si::euler {

MaterialModel void_material() {
  return MaterialModel{};
}

MaterialModel make_material(const NullMaterial& nm) {
  MaterialModel m;
  m.name = nm.name;
  m.rho0_kg_m3 = nm.density_kg_m3;
  m.pressure_cutoff_Pa = std::min(0.0, nm.pressure_cutoff_Pa);
  if (nm.eos.kind == EosKind::linear_polynomial) {
    m.kind = MaterialKind::polynomial;
    m.c = nm.eos.polynomial.c;
    m.tension_quadratic = nm.eos.polynomial.tension_quadratic;
  } else {
    m.kind = MaterialKind::gruneisen;
    m.gruneisen = nm.eos.gruneisen;
  }
  return m;
}

MaterialModel ideal_gas(const std::string& name, double gamma, double rho0_kg_m3) {
  MaterialModel m;
  m.name = name;
  m.kind = MaterialKind::polynomial;
  m.rho0_kg_m3 = rho0_kg_m3;
  m.c = {0, 0, 0, 0, gamma - 1.0, gamma - 1.0, 0};
  m.pressure_cutoff_Pa = 0.0;
  return m;
}

MaterialModel hugoniot_material(const std::string& name, double rho0, double c0, double k) {
  MaterialModel m;
  m.name = name;
  m.kind = MaterialKind::polynomial;
  m.rho0_kg_m3 = rho0;
  m.c = hugoniot_polynomial(rho0, c0, k);
  return m;
}

std::array<double, 7> hugoniot_polynomial(double rho0, double c0, double k) {
  const double c1 = rho0 * c0 * c0;
  return {0.0, c1, (2.0 * k - 1.0) * c1, (k - 1.0) * (3.0 * k - 1.0) * c1, 0.0, 0.0, 0.0};
}

namespace {

// Polynomial: returns P and dP/drho at constant e (the isentropic term is added by the caller).
inline void polynomial(const MaterialModel& m, double rho, double e, double& p, double& dp_drho,
                       double& dp_de) {
  const double r0 = m.rho0_kg_m3;
  const double mu = rho / r0 - 1.0;
  const double E = r0 * e; // energy per unit reference volume
  // LS-DYNA: in tension (mu < 0) the C2 mu^2 and C6 mu^2 terms are dropped.
  const double q = (mu < 0.0 && !m.tension_quadratic) ? 0.0 : 1.0;
  const auto& c = m.c;
  p = c[0] + mu * (c[1] + mu * (q * c[2] + mu * c[3])) + (c[4] + mu * (c[5] + q * mu * c[6])) * E;
  const double dp_dmu =
      c[1] + mu * (2.0 * q * c[2] + 3.0 * mu * c[3]) + (c[5] + 2.0 * q * mu * c[6]) * E;
  dp_drho = dp_dmu / r0;
  dp_de = (c[4] + mu * (c[5] + q * mu * c[6])) * r0;
}

inline double gruneisen_p(const MaterialModel& m, double rho, double e) {
  const auto& g = m.gruneisen;
  const double r0 = m.rho0_kg_m3;
  const double mu = rho / r0 - 1.0;
  const double E = r0 * e;
  const double c2 = g.c_m_s * g.c_m_s;
  if (mu > 0.0) {
    const double num = r0 * c2 * mu * (1.0 + (1.0 - 0.5 * g.gamma0) * mu - 0.5 * g.a * mu * mu);
    const double den = 1.0 - (g.s1 - 1.0) * mu - g.s2 * mu * mu / (mu + 1.0) -
                       g.s3 * mu * mu * mu / ((mu + 1.0) * (mu + 1.0));
    return num / (den * den) + (g.gamma0 + g.a * mu) * E;
  }
  return r0 * c2 * mu + (g.gamma0 + g.a * mu) * E;
}

} // namespace

double eos_pressure_raw(const MaterialModel& m, double rho, double e) {
  switch (m.kind) {
  case MaterialKind::polynomial: {
    double p, a, b;
    polynomial(m, rho, e, p, a, b);
    return p;
  }
  case MaterialKind::gruneisen:
    return gruneisen_p(m, rho, e);
  case MaterialKind::empty:
    return 0.0;
  }
  return 0.0;
}

EosState eos_evaluate(const MaterialModel& m, double rho, double e) {
  double p = 0, dp_drho = 0, dp_de = 0;
  if (m.kind == MaterialKind::polynomial) {
    polynomial(m, rho, e, p, dp_drho, dp_de);
  } else if (m.kind == MaterialKind::gruneisen) {
    p = gruneisen_p(m, rho, e);
    const double h = 1e-6 * rho;
    dp_drho = (gruneisen_p(m, rho + h, e) - gruneisen_p(m, rho - h, e)) / (2.0 * h);
    dp_de = (m.gruneisen.gamma0 + m.gruneisen.a * (rho / m.rho0_kg_m3 - 1.0)) * m.rho0_kg_m3;
  } else {
    return {0.0, 0.0};
  }
  // c^2 = dP/drho|_e + P/rho^2 dP/de|_rho (isentropic), with the uncut pressure.
  double c2 = dp_drho + p / (rho * rho) * dp_de;
  // Floor: a material in tension or at the cutoff still carries waves at about its reference
  // sound speed; using it keeps the step estimate conservative.
  const double c2_ref = (m.kind == MaterialKind::polynomial)
                            ? m.c[1] / m.rho0_kg_m3
                            : m.gruneisen.c_m_s * m.gruneisen.c_m_s;
  c2 = std::max(c2, std::max(c2_ref, 1e-12));
  return {std::max(p, m.pressure_cutoff_Pa), c2};
}

} // namespace si::euler
