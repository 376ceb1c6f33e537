#include "keyword/springs.hpp"

#include "core/error.hpp"

#include <cmath>
#include <map>
#include <numbers>

namespace si::keyword {
namespace {

using V3 = std::array<double, 3>;

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

} // namespace

std::vector<GroundSpring> ground_springs(const ShellMesh& m, std::array<bool, 2> planes,
                                         const SpringConfig& cfg) {
  const bool friction = cfg.model == "friction";
  if (!friction && cfg.model != "per_node")
    throw InputError("", 0, "target.springs.model", "expected \"per_node\" or \"friction\"");
  const auto on_plane = [&](int n, int axis) {
    return planes[axis] && on_symmetry_plane(axis == 0 ? m.x[n] : m.y[n]);
  };
  const auto pos = [&](int n) { return V3{m.x[n], m.y[n], m.z[n]}; };
  // Free edges (one element) not on a symmetry plane -> their element.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (std::size_t e = 0; e < m.quads.size(); ++e)
    for (int i = 0; i < 4; ++i) {
      const int a = m.quads[e][i], b = m.quads[e][(i + 1) % 4];
      auto& v = edges[{std::min(a, b), std::max(a, b)}];
      ++v.first;
      v.second = static_cast<int>(e);
    }
  std::map<int, std::vector<std::array<double, 4>>> normals; // direction, half edge length
  for (const auto& [k, v] : edges) {
    const bool on = (on_plane(k.first, 0) && on_plane(k.second, 0)) ||
                    (on_plane(k.first, 1) && on_plane(k.second, 1));
    if (v.first != 1 || on) continue;
    const auto& q = m.quads[static_cast<std::size_t>(v.second)];
    V3 r31, r42, t;
    for (int c = 0; c < 3; ++c) {
      r31[c] = pos(q[2])[c] - pos(q[0])[c];
      r42[c] = pos(q[3])[c] - pos(q[1])[c];
      t[c] = pos(k.second)[c] - pos(k.first)[c];
    }
    const V3 d = cross(t, cross(r31, r42));
    const double l = norm(d), half = 0.5 * norm(t);
    for (int end : {k.first, k.second})
      normals[end].push_back({d[0] / l, d[1] / l, d[2] / l, half});
  }
  std::vector<GroundSpring> out;
  auto add = [&](int n, V3 dir, double trib) {
    const double share = (on_plane(n, 0) ? 0.5 : 1.0) * (on_plane(n, 1) ? 0.5 : 1.0);
    const double fy =
        friction ? cfg.clamped_faces * cfg.friction_coefficient * cfg.clamp_line_load_N_m * trib
                 : cfg.yield_force_N * share;
    const double k = friction ? fy / cfg.slip_at_yield_m : cfg.stiffness_N_m * share;
    out.push_back({n, dir, k, fy});
  };
  const NodeSet* edge = m.find_set("edge_all");
  if (!edge) throw InputError("", 0, "target", "mesh has no edge_all node set");
  for (int n : edge->nodes) {
    const auto it = normals.find(n);
    if (it == normals.end())
      throw InputError("", 0, "target.springs", "springs need boundary nodes");
    if (cfg.directions == "xyz") {
      double trib = 0;
      for (const auto& d : it->second) trib += d[3];
      for (const V3& d : {V3{1, 0, 0}, V3{0, 1, 0}, V3{0, 0, 1}}) add(n, d, trib);
      continue;
    }
    std::vector<std::array<double, 4>> dirs;
    for (auto d : it->second) {
      bool merged = false;
      for (auto& u : dirs) {
        const double c = u[0] * d[0] + u[1] * d[1] + u[2] * d[2];
        if (std::abs(c) > std::cos(30.0 * std::numbers::pi / 180.0)) {
          const double s = c < 0 ? -1.0 : 1.0;
          for (int k = 0; k < 3; ++k) u[k] += s * d[k];
          const double l = norm({u[0], u[1], u[2]});
          for (int k = 0; k < 3; ++k) u[k] /= l;
          u[3] += d[3];
          merged = true;
          break;
        }
      }
      if (!merged) dirs.push_back(d);
    }
    for (const auto& d : dirs) add(n, {d[0], d[1], d[2]}, d[3]);
  }
  return out;
}

} // namespace si::keyword
