#include "meshing/projectile.hpp"

#include "core/error.hpp"
#include "meshing/gmsh_session.hpp"
#include "meshing/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/core.h>
#include <gmsh.h>
#include <numbers>

namespace si::meshing {
namespace {

Vec3 vertex(const VolumeMesh& m, int i) {
  return node_point(m, i);
}

/// 6 x signed volume of tet (a, b, c, d).
double det6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

/// Barycentric coordinates of a tet as affine functions: lambda_i(p) = g[i] . p + c[i].
struct Barycentric {
  std::array<Vec3, 4> g;
  std::array<double, 4> c;
  Vec3 lo, hi; ///< bounding box
};

Barycentric barycentric(const VolumeMesh& m, const std::array<int, 4>& t) {
  const Vec3 v0 = vertex(m, t[0]), v1 = vertex(m, t[1]), v2 = vertex(m, t[2]), v3 = vertex(m, t[3]);
  // Columns of A are the edges from v0; the rows of A^-1 are the gradients of lambda_1..3.
  const Vec3 a{v1[0] - v0[0], v1[1] - v0[1], v1[2] - v0[2]};
  const Vec3 b{v2[0] - v0[0], v2[1] - v0[1], v2[2] - v0[2]};
  const Vec3 c{v3[0] - v0[0], v3[1] - v0[1], v3[2] - v0[2]};
  const Vec3 bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
  const double det = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
  Barycentric r;
  r.g[1] = {bc[0] / det, bc[1] / det, bc[2] / det};
  r.g[2] = {ca[0] / det, ca[1] / det, ca[2] / det};
  r.g[3] = {ab[0] / det, ab[1] / det, ab[2] / det};
  r.g[0] = {-(r.g[1][0] + r.g[2][0] + r.g[3][0]), -(r.g[1][1] + r.g[2][1] + r.g[3][1]),
            -(r.g[1][2] + r.g[2][2] + r.g[3][2])};
  for (int i = 1; i < 4; ++i) r.c[i] = -(r.g[i][0] * v0[0] + r.g[i][1] * v0[1] + r.g[i][2] * v0[2]);
  r.c[0] = 1.0 - r.c[1] - r.c[2] - r.c[3];
  for (int d = 0; d < 3; ++d) {
    r.lo[d] = std::min({v0[d], v1[d], v2[d], v3[d]});
    r.hi[d] = std::max({v0[d], v1[d], v2[d], v3[d]});
  }
  return r;
}

/// The sample lattice of a grid: s^3 samples per cell, centres at origin + (m + 1/2) d.
struct Samples {
  const GridSpec& grid;
  std::array<double, 3> d{}; ///< sample spacing
  std::array<long, 3> n{};   ///< samples per axis over the whole grid
  /// Sample index range [first, last] whose centres lie in [a, b] along `axis`.
  std::pair<long, long> range(int axis, double a, double b) const {
    const double o = grid.origin[axis];
    const long first = std::max(0L, static_cast<long>(std::ceil((a - o) / d[axis] - 0.5)));
    const long last = std::min(n[axis] - 1, static_cast<long>(std::floor((b - o) / d[axis] - 0.5)));
    return {first, last};
  }
};

/// Clips the sample row (y, z) against lambda_i >= -eps of tet `t`: the x interval [xlo, xhi]
/// inside, or false when the row misses the tet.
bool row_interval(const Barycentric& t, double y, double z, double& xlo, double& xhi) {
  const double eps = 1e-12;
  xlo = -1e300;
  xhi = 1e300;
  for (int i = 0; i < 4; ++i) {
    const double a = t.g[i][0];
    const double b = t.g[i][1] * y + t.g[i][2] * z + t.c[i] + eps;
    if (a > 0)
      xlo = std::max(xlo, -b / a);
    else if (a < 0)
      xhi = std::min(xhi, -b / a);
    else if (b < 0)
      return false;
  }
  return !(xlo > xhi);
}

/// Marks the samples of layer [z_first, z_last] inside tet `t` in `mask` (x fastest, over the
/// sample box `lo`..`lo` + (nx, ny) touched by the mesh).
void mark_tet(const Barycentric& t, const Samples& g, long z_first, long z_last,
              const std::array<long, 3>& lo, long nx, long ny, std::vector<std::uint8_t>& mask) {
  auto [za, zb] = g.range(2, t.lo[2], t.hi[2]);
  za = std::max(za, z_first);
  zb = std::min(zb, z_last);
  const auto [ya, yb] = g.range(1, t.lo[1], t.hi[1]);
  const auto [xa, xb] = g.range(0, t.lo[0], t.hi[0]);
  for (long mz = za; mz <= zb; ++mz) {
    const double z = g.grid.origin[2] + (mz + 0.5) * g.d[2];
    for (long my = ya; my <= yb; ++my) {
      const double y = g.grid.origin[1] + (my + 0.5) * g.d[1];
      double xlo = 0, xhi = 0;
      if (!row_interval(t, y, z, xlo, xhi)) continue;
      auto [mxa, mxb] = g.range(0, xlo, xhi);
      mxa = std::max(mxa, xa);
      mxb = std::min(mxb, xb);
      if (mxa > mxb) continue;
      const long base = ((mz - z_first) * ny + (my - lo[1])) * nx - lo[0];
      std::fill(mask.begin() + (base + mxa), mask.begin() + (base + mxb + 1), std::uint8_t{1});
    }
  }
}

} // namespace

VolumeMesh make_projectile(const ProjectileConfig& cfg, double mesh_size_m) {
  if (!(cfg.length_m > 0) || !std::isfinite(cfg.length_m))
    throw InputError("", 0, "projectile.length_m",
                     fmt::format("must be > 0, got {}", cfg.length_m));
  if (!(cfg.diameter_m > 0) || !std::isfinite(cfg.diameter_m))
    throw InputError("", 0, "projectile.diameter_m",
                     fmt::format("must be > 0, got {}", cfg.diameter_m));
  const double r = 0.5 * cfg.diameter_m;
  const double volume = std::numbers::pi * r * r * cfg.length_m;
  // About 8.5 V / h^3 tets for size h; refuse sizes that would need tens of millions.
  const double min_size = std::cbrt(8.5 * volume / 2.0e7);
  if (!(mesh_size_m >= min_size) || !std::isfinite(mesh_size_m))
    throw InputError("", 0, "projectile mesh size",
                     fmt::format("must be a length >= {:.3g} m (finer needs > 2e7 tets), got {}",
                                 min_size, mesh_size_m));

  GmshSession gmsh_session("projectile");
  namespace occ = gmsh::model::occ;
  occ::addCylinder(cfg.aim_point_m[0], cfg.aim_point_m[1], cfg.standoff_m, 0, 0, cfg.length_m, r);
  occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * mesh_size_m);
  gmsh::option::setNumber("Mesh.MeshSizeMax", mesh_size_m);
  gmsh_session.generate(3);
  VolumeMesh m = gmsh_session.to_volume_mesh();
  if (m.tets.empty()) throw std::runtime_error("Gmsh produced no tetrahedra for the projectile");
  for (auto& t : m.tets)
    if (det6(vertex(m, t[0]), vertex(m, t[1]), vertex(m, t[2]), vertex(m, t[3])) < 0)
      std::swap(t[1], t[2]);
  return m;
}

double mesh_volume(const VolumeMesh& m) {
  double v = 0;
  for (const auto& t : m.tets)
    v += det6(vertex(m, t[0]), vertex(m, t[1]), vertex(m, t[2]), vertex(m, t[3])) / 6.0;
  return v;
}

std::vector<double> cell_volume_fractions(const VolumeMesh& mesh, const GridSpec& grid,
                                          int samples_per_axis) {
  if (samples_per_axis < 1 || samples_per_axis > 64)
    throw InputError("", 0, "samples_per_axis",
                     fmt::format("must be in [1, 64], got {}", samples_per_axis));
  for (int d = 0; d < 3; ++d)
    if (grid.cells[d] < 0 || !(grid.spacing[d] > 0))
      throw InputError("", 0, "grid", "cell counts must be >= 0 and spacings > 0");
  std::vector<double> frac(grid.num_cells(), 0.0);
  if (frac.empty() || mesh.tets.empty()) return frac;

  const int s = samples_per_axis;
  Samples g{grid};
  std::array<long, 3> lo{0, 0, 0}, hi{}; // sample range touched by the mesh (inclusive)
  std::vector<Barycentric> tets(mesh.tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e) tets[e] = barycentric(mesh, mesh.tets[e]);
  Vec3 mlo{1e300, 1e300, 1e300}, mhi{-1e300, -1e300, -1e300};
  for (const auto& t : tets)
    for (int a = 0; a < 3; ++a) {
      mlo[a] = std::min(mlo[a], t.lo[a]);
      mhi[a] = std::max(mhi[a], t.hi[a]);
    }
  for (int a = 0; a < 3; ++a) {
    g.d[a] = grid.spacing[a] / s;
    g.n[a] = static_cast<long>(grid.cells[a]) * s;
    std::tie(lo[a], hi[a]) = g.range(a, mlo[a], mhi[a]);
    if (lo[a] > hi[a]) return frac; // mesh outside the grid
  }

  // Bucket the tets by the cell layer (k) their z-extent touches; each layer is then filled by one
  // thread into its own sample mask, so the result needs no atomics and is thread-count
  // independent.
  const int k0 = static_cast<int>(lo[2] / s), k1 = static_cast<int>(hi[2] / s);
  std::vector<std::vector<int>> layer_tets(static_cast<std::size_t>(k1 - k0 + 1));
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const auto [a, b] = g.range(2, tets[e].lo[2], tets[e].hi[2]);
    if (a > b) continue;
    for (long k = a / s; k <= b / s; ++k) layer_tets[k - k0].push_back(static_cast<int>(e));
  }
  const long nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1;
  const double inv_samples = 1.0 / (static_cast<double>(s) * s * s);

#pragma omp parallel
  {
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(nx * ny * s));
#pragma omp for schedule(dynamic, 1)
    for (int k = k0; k <= k1; ++k) {
      std::fill(mask.begin(), mask.end(), 0);
      const long z_first = std::max(lo[2], static_cast<long>(k) * s);
      const long z_last = std::min(hi[2], static_cast<long>(k) * s + s - 1);
      for (int e : layer_tets[k - k0]) mark_tet(tets[e], g, z_first, z_last, lo, nx, ny, mask);
      // Count the marked samples of each cell of this layer.
      for (long mz = z_first; mz <= z_last; ++mz)
        for (long my = lo[1]; my <= hi[1]; ++my) {
          const long base = ((mz - z_first) * ny + (my - lo[1])) * nx - lo[0];
          const int j = static_cast<int>(my / s);
          for (long mx = lo[0]; mx <= hi[0]; ++mx)
            if (mask[static_cast<std::size_t>(base + mx)])
              frac[grid.index(static_cast<int>(mx / s), j, k)] += inv_samples;
        }
    }
  }
  return frac;
}

} // namespace si::meshing
