#pragma once
// The gelatin projectile as a Gmsh volume mesh and the volume fraction it gives to the cells of a
// structured grid (the Euler part's initial condition).
#include "core/case.hpp"
#include "core/grid.hpp"
#include "core/mesh.hpp"

#include <vector>

namespace si::meshing {

/// Linear tetrahedra of the cylinder (OCC), axis along z, nose at z = standoff_m, tail at
/// standoff_m + length_m, axis through (aim_point_m[0], aim_point_m[1]); target element size
/// `mesh_size_m` (> 0). Every tet has positive volume (node order fixed after Gmsh).
VolumeMesh make_projectile(const ProjectileConfig& cfg, double mesh_size_m);

/// Fraction of each cell of `grid` (index GridSpec::index) inside the tet mesh, estimated with
/// samples_per_axis^3 sample points per cell at the centres of a regular sub-grid. Each tet fills
/// the sample rows it crosses by clipping the row against its four faces, so the cost grows with
/// the number of sample rows through the mesh, not with cells x tets. The mesh must not
/// self-overlap (a Gmsh mesh does not); samples on shared faces are counted once.
std::vector<double> cell_volume_fractions(const VolumeMesh& mesh, const GridSpec& grid,
                                          int samples_per_axis);

/// Sum of the tet volumes, m^3.
double mesh_volume(const VolumeMesh& mesh);

} // namespace si::meshing
