#pragma once
// Mesh quality figures printed by `softimpact mesh` and asserted by the tests.
#include "core/mesh.hpp"

#include <cstddef>

namespace si::meshing {

struct MeshQuality {
  std::size_t elements = 0;
  double min_size_m = 0;          ///< smallest element's shortest edge
  double max_size_m = 0;          ///< largest element's longest edge
  double min_scaled_jacobian = 0; ///< 1 = perfect square / regular tet; <= 0 = inverted
  bool all_quads = false;         ///< shells: every element a proper 4-node quad
};

/// Quads: scaled Jacobian at each corner = (e1 x e2) . n / (|e1||e2|) with n the element normal
/// from the diagonals (so a warped or folded quad shows up negative); element value = corner min.
MeshQuality shell_quality(const ShellMesh& mesh);
/// Tets: Verdict's scaled Jacobian, sqrt(2) det(e1, e2, e3) / (|e1||e2||e3|) minimised over the
/// corners (1 for the regular tet). all_quads is false.
MeshQuality volume_quality(const VolumeMesh& mesh);

} // namespace si::meshing
