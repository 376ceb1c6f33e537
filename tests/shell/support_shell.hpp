#pragma once
// Meshes and measurements shared by the shell tests.
#include "core/mesh.hpp"
#include "shell/shell_solver.hpp"

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace si::shell::test {

/// One isotropic layer of thickness h with `points` Gauss points.
ShellSection single_layer(double h, int points);
ShellMaterial isotropic(double E, double nu, double rho);

/// Clamped square plate (a = 1, h = 0.01, steel, nu = 0.3) under uniform pressure q = 150 Pa on
/// an n x n mesh by dynamic relaxation; returns alpha = w_max D / (q a^4) and the hourglass to
/// internal energy ratio.
std::pair<double, double> clamped_plate_pressure_alpha(int n);

/// Pinched cylinder with rigid diaphragms (R = 300, L = 600, t = 3, E = 3e6, nu = 0.3, two unit
/// radial loads), one eighth on an n x n mesh, dynamic relaxation (kinetic damping); returns the
/// radial displacement under the load and the hourglass to internal energy ratio.
std::pair<double, double> pinched_cylinder(int n);

/// MacNeal-Harder membrane patch 0.24 x 0.12: 4 corner nodes (0..3), 4 interior (4..7), 5 quads.
ShellMesh patch_mesh();

/// Quarter of a cylindrical roof: axis along y, x = R sin(phi), z = R (cos(phi) - 1),
/// phi in [0, angle], y in [0, length]. Node (i, j) = i + j (n_arc + 1), i along phi.
/// Sets: "crown" (phi = 0), "free_edge" (phi = angle), "midspan" (y = 0), "diaphragm" (y = L).
ShellMesh roof_mesh(double radius, double length, double angle_deg, int n_arc, int n_axial);

/// Element resultants (N, M: xx yy xy) rotated from the element frame to the global x-y axes
/// (flat elements in z = const): out[0..2] = N, out[3..5] = M.
std::array<double, 6> global_resultants(const ShellSolver& s, std::size_t e);

/// Mean period from the zero crossings (both ways) of a sampled signal (linear interpolation).
double mean_period(const std::vector<double>& t, const std::vector<double>& s);

/// Copies of a solver's node positions and (angular) velocities to edit in a test and put back
/// with put_nodes (set_positions, set_velocity, set_angular_velocity).
struct NodeArrays {
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz;
};
NodeArrays nodes_of(const ShellSolver& s);
void put_nodes(ShellSolver& s, const NodeArrays& a);

/// A fabric plate (16 x 16, three layers) on elastic-plastic edge springs under a strong central
/// pressure: damage, failed points, eroded elements and slipping springs within a few hundred
/// steps; `nonlocal`: nonlocal erosion over 10 mm. The solver is kept in `keep`.
ShellSolver& damaged_plate(std::unique_ptr<ShellSolver>& keep, bool nonlocal);

} // namespace si::shell::test
