#pragma once
// Plain mesh arrays produced by meshing/ (Gmsh) and consumed by the solver and the writers.
// Conventions (every module relies on them):
//  - SI units; the projectile travels along -z and strikes the target at the origin.
//  - The flat plate lies in z = 0, centred on the origin; the half-ring is concave towards +z
//    (impact on the inner surface, as in the fan-case tests), its crown touches the origin and its
//    axis is parallel to y. For a side impact the ring is rotated about its axis so that the impact
//    point is still the origin with the local normal along +z.
//  - Quads are ordered counter-clockwise seen from the projectile side (normal towards +z there).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace si {

struct NodeSet {
  std::string name;       ///< e.g. "edge_all", "edge_xmin", "probe_edge_middle"
  std::vector<int> nodes; ///< 0-based node indices
};

/// Whether a node coordinate lies on a symmetry plane (x = 0 or y = 0) of a symmetric model:
/// exactly, because meshing::make_target(cfg, sym) puts the nodes of the planes on them.
inline bool on_symmetry_plane(double coordinate) {
  return coordinate == 0.0;
}

struct ShellMesh {
  std::vector<double> x, y, z;              ///< node coordinates, m
  std::vector<std::array<int, 4>> quads;    ///< node indices per element
  std::vector<std::array<double, 3>> fibre; ///< per element: 0 deg material direction (unit)
  std::vector<NodeSet> node_sets;

  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_elements() const { return quads.size(); }
  const NodeSet* find_set(std::string_view name) const {
    for (const auto& s : node_sets)
      if (s.name == name) return &s;
    return nullptr;
  }
};

/// Linear tetrahedra (the projectile volume mesh).
struct VolumeMesh {
  std::vector<double> x, y, z;
  std::vector<std::array<int, 4>> tets;
  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_elements() const { return tets.size(); }
};

} // namespace si
