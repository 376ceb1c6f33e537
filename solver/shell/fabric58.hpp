#pragma once
// MAT 58-like continuum-damage fabric law (Matzenmiller-Lubliner-Taylor), plane stress per
// through-thickness point, in the layer's material axes (a = 0 deg fibres, b transverse).
// Contract between the shell element (caller) and the material (this file's owner):
//  - the element passes TOTAL strains in material axes (engineering shear g12 = 2 e12), a chunk of
//    points at a time (SoA), and receives stresses; the material keeps its own history per point;
//  - damage never decreases; a point whose erosion criterion is met gets failed[i] = 1 and returns
//    zero stress from then on; the element erodes when all its points have failed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace si::shell {

/// Constants derived once from the card (effective strains at strength, damage exponents, ...).
struct Fabric58Model {
  Fabric58 card;                     ///< the user's values, unchanged
  std::vector<std::string> warnings; ///< e.g. strain at strength raised to 1.1 X / E
  // Derived values; the owner of this file may add members.
  double e11t = 0, e11c = 0, e22t = 0, e22c = 0, gms = 0; ///< effective strains at strength
  double m11t = 0, m11c = 0, m22t = 0, m22c = 0, m12 = 0; ///< damage exponents
};

Fabric58Model prepare_fabric58(const Fabric58& card);

/// History of every integration point (structs of arrays). The owner may add arrays.
struct Fabric58State {
  std::vector<double> wa, wb, ws;        ///< damage in a, b and shear, 0..1
  std::vector<double> eps_eff;           ///< effective strain used by the erosion criterion
  std::vector<std::uint8_t> failed;      ///< 1 = point failed (erosion criterion met)
  void resize(std::size_t n);
};

/// Updates points [first, first + count) of `state`: strains in, stresses out (Pa).
void fabric58_update(const Fabric58Model& model, Fabric58State& state, std::size_t first,
                     std::size_t count, const double* e11, const double* e22, const double* g12,
                     double* s11, double* s22, double* s12);

/// Plane-stress dilatational wave speed of the undamaged material (critical time step), m/s.
double fabric58_wave_speed(const Fabric58Model& model);

} // namespace si::shell
