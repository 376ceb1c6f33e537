#pragma once
// Equations of state of the Euler materials (docs/euler.md, "Materials"). Pure functions: the hot
// loops call them per material per cell, so they take a flat MaterialModel and no virtual calls.
#include "core/case.hpp"

#include <array>
#include <string>

namespace si::euler {

enum class MaterialKind : unsigned char { empty, polynomial, gruneisen };

/// One Euler material, flattened for the kernels. `empty` is the void: no mass, zero pressure.
struct MaterialModel {
  std::string name = "void";
  MaterialKind kind = MaterialKind::empty;
  double rho0_kg_m3 = 0.0;       ///< reference density of the EOS (mu = rho / rho0 - 1)
  double pressure_cutoff_Pa = 0; ///< most negative pressure allowed (<= 0)
  std::array<double, 7> c{0, 0, 0, 0, 0, 0, 0}; ///< linear polynomial C0..C6
  bool tension_quadratic = false; ///< keep C2 mu^2 and C6 mu^2 for mu < 0 (LS-DYNA drops them)
  GruneisenEos gruneisen;
};

/// The void (empty) material.
MaterialModel void_material();
/// A null material (no deviatoric stress) with its EOS, from the case's material card.
MaterialModel make_material(const NullMaterial& m);
/// Ideal gas through the polynomial form: C4 = C5 = gamma - 1, E per unit initial volume, so that
/// P = (gamma - 1) rho e for any reference density rho0.
MaterialModel ideal_gas(const std::string& name, double gamma, double rho0_kg_m3);
/// A null material with the polynomial EOS of the linear Hugoniot Us = c0 + k up (below), no
/// cutoff: the usual test and benchmark gelatin or water.
MaterialModel hugoniot_material(const std::string& name, double rho0_kg_m3, double c0_m_s,
                                double k);
/// Polynomial EOS reproducing the linear Hugoniot Us = c0 + k up to third order in mu
/// (C1 = rho0 c0^2, C2 = (2k - 1) C1, C3 = (k - 1)(3k - 1) C1), C0 = C4..C6 = 0.
std::array<double, 7> hugoniot_polynomial(double rho0_kg_m3, double c0_m_s, double k);

/// EOS pressure before the cutoff; `e` is the specific internal energy (J/kg).
double eos_pressure_raw(const MaterialModel& m, double rho, double e);

struct EosState {
  double p;  ///< pressure after the cutoff, Pa
  double c2; ///< squared sound speed, m^2/s^2 (floored, see eos.cpp)
};
/// Pressure (clipped at the cutoff) and sound speed squared.
EosState eos_evaluate(const MaterialModel& m, double rho, double e);

} // namespace si::euler
