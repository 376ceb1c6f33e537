#pragma once
// Helpers shared by the meshing tests (unit and verification).
#include "core/case.hpp"
#include "core/grid.hpp"
#include "core/mesh.hpp"

#include <vector>

namespace si::meshing::test {

/// The default projectile meshed at tet size h, once per process (meshing is the slow part).
const VolumeMesh& projectile_mesh(double h);

/// Sum of fraction x cell volume, m^3.
double grid_integral(const std::vector<double>& fractions, const GridSpec& g);

/// Cubic cells of size h around the projectile with one cell of margin, the origin shifted by a
/// fraction of a cell so that the cylinder does not line up with the grid.
GridSpec grid_around(const ProjectileConfig& p, double h, double shift = 0.37);

} // namespace si::meshing::test
