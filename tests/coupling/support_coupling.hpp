#pragma once
// Small coupled set-ups shared by the coupling tests: a gelatin cylinder or sphere above a square
// shell plate in z = 0 (a node plane of the Euler grid), outflow on every Euler face.
#include "coupling/coupling.hpp"

#include <memory>

namespace si::coupling::test {

struct RigParams {
  double cell_m = 0.01;
  double half_width_m = 0.1; ///< Euler grid and plate span [-w, w]^2
  double below_m = 0.03;     ///< Euler grid below the plate
  double above_m = 0.09;     ///< Euler grid above the plate
  int plate_elements = 20;   ///< per side
  double plate_thickness_m = 0.01;
  double plate_density = 7800, plate_E = 2.0e11;
  bool fixed_edges = true;
  /// > 0: the edges (all DOFs) on elastic-plastic springs of this yield force per node, N, and
  /// stiffness `spring_stiffness_N_m` (set fixed_edges = false).
  double spring_yield_N = 0.0;
  double spring_stiffness_N_m = 1.0e6;
  double erosion_strain = 0.0; ///< plate: elastic max-strain erosion (0 = off)
  bool sphere = false;         ///< sphere of radius `radius_m` instead of a cylinder
  double radius_m = 0.025, length_m = 0.05, standoff_m = 0.005;
  double velocity_m_s = 100; ///< along -z
  double rho0 = 1000, c0 = 1500, s_hugoniot = 2.0;
  CouplingOptions coupling{};
};

struct Rig {
  std::unique_ptr<euler::EulerSolver> euler;
  std::unique_ptr<shell::ShellSolver> shell;
  std::unique_ptr<CoupledStepper> stepper;
  double projectile_mass = 0;
};

Rig make_rig(const RigParams& p);
/// Gelatin mass in cells whose centre lies more than one cell below z = 0.
double mass_below(const euler::EulerSolver& e, double cell_m);

} // namespace si::coupling::test
