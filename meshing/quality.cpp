#include "meshing/quality.hpp"

#include "meshing/vec3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace si::meshing {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

} // namespace

MeshQuality shell_quality(const ShellMesh& m) {
  MeshQuality q;
  q.elements = m.num_elements();
  q.all_quads = true;
  q.min_size_m = inf;
  q.max_size_m = 0;
  q.min_scaled_jacobian = inf;
  const int nn = static_cast<int>(m.num_nodes());
  for (const auto& e : m.quads) {
    bool proper = true;
    for (int a = 0; a < 4; ++a) {
      if (e[a] < 0 || e[a] >= nn) proper = false;
      for (int b = 0; b < a; ++b)
        if (e[a] == e[b]) proper = false;
    }
    if (!proper) { // degenerate (triangle stored as quad) or bad index
      q.all_quads = false;
      q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, 0.0);
      continue;
    }
    std::array<Vec3, 4> p;
    for (int a = 0; a < 4; ++a) p[a] = node_point(m, e[a]);
    Vec3 n = cross(sub(p[2], p[0]), sub(p[3], p[1]));
    const double nl = norm(n);
    double shortest = inf, longest = 0, sj = inf;
    for (int a = 0; a < 4; ++a) {
      const Vec3 e1 = sub(p[(a + 1) % 4], p[a]);
      const Vec3 e2 = sub(p[(a + 3) % 4], p[a]);
      const double l1 = norm(e1), l2 = norm(e2);
      shortest = std::min(shortest, l1);
      longest = std::max(longest, l1);
      sj =
          std::min(sj, (nl > 0 && l1 > 0 && l2 > 0) ? dot(cross(e1, e2), n) / (nl * l1 * l2) : 0.0);
    }
    q.min_size_m = std::min(q.min_size_m, shortest);
    q.max_size_m = std::max(q.max_size_m, longest);
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, sj);
  }
  if (q.elements == 0) q = MeshQuality{};
  return q;
}

MeshQuality volume_quality(const VolumeMesh& m) {
  MeshQuality q;
  q.elements = m.num_elements();
  if (q.elements == 0) return q;
  q.min_size_m = inf;
  q.min_scaled_jacobian = inf;
  // Corner a's three edges, ordered so that det > 0 for a positively oriented tet (0,1,2,3).
  static constexpr int corner[4][3] = {{1, 2, 3}, {0, 3, 2}, {3, 0, 1}, {2, 1, 0}};
  for (const auto& t : m.tets) {
    std::array<Vec3, 4> p;
    for (int a = 0; a < 4; ++a) p[a] = node_point(m, t[a]);
    double shortest = inf, longest = 0, sj = inf;
    for (int a = 0; a < 4; ++a) {
      const Vec3 e1 = sub(p[corner[a][0]], p[a]), e2 = sub(p[corner[a][1]], p[a]),
                 e3 = sub(p[corner[a][2]], p[a]);
      const double l1 = norm(e1), l2 = norm(e2), l3 = norm(e3);
      for (double l : {l1, l2, l3}) {
        shortest = std::min(shortest, l);
        longest = std::max(longest, l);
      }
      const double den = l1 * l2 * l3;
      sj = std::min(sj, den > 0 ? std::sqrt(2.0) * dot(cross(e1, e2), e3) / den : 0.0);
    }
    q.min_size_m = std::min(q.min_size_m, shortest);
    q.max_size_m = std::max(q.max_size_m, longest);
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, sj);
  }
  return q;
}

} // namespace si::meshing
