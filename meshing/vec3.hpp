#pragma once
// Small 3-vector helpers shared by the mesh builders, the quality measures and their tests.
#include <array>
#include <cmath>

namespace si::meshing {

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

/// Node i of any mesh with x, y, z coordinate arrays.
template <class Mesh>
Vec3 node_point(const Mesh& m, int i) {
  return {m.x[i], m.y[i], m.z[i]};
}

} // namespace si::meshing
