#pragma once
// Synthetic frames for the results and rendering tests (and the size/time measurements in
// docs/results.md): a square plate dented by a Gaussian with a matching damage field and an eroded
// hole at the centre, and a grid holding a gelatin cylinder above it. Header-only so the io tests
// can use it too.
#include "core/frame.hpp"

#include <cmath>
#include <cstddef>

namespace si::test {

struct PlateSpec {
  int n = 20; ///< elements per side
  double side_m = 0.6096;
  double dent_m = 0.02; ///< centre deflection along -z
  double damage_radius_m = 0.12;
  double hole_radius_m = 0.03; ///< elements with centre inside are eroded
};

inline ShellFrame synthetic_plate(const PlateSpec& p = {}) {
  ShellFrame s;
  const int np = p.n + 1;
  const double h = p.side_m / p.n;
  auto dent = [&](double x, double y) {
    return p.dent_m * std::exp(-(x * x + y * y) / (0.15 * 0.15));
  };
  FieldArray disp{"displacement", "m", 3, {}}, vel{"velocity", "m/s", 3, {}};
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) {
      const double x = -0.5 * p.side_m + i * h, y = -0.5 * p.side_m + j * h;
      const double w = dent(x, y);
      s.x.push_back(x);
      s.y.push_back(y);
      s.z.push_back(-w);
      disp.values.insert(disp.values.end(), {0.001 * x, 0.0, -w});
      vel.values.insert(vel.values.end(), {0.0, 0.0, -100.0 * w / p.dent_m});
    }
  FieldArray damage{"damage_mean", "1", 1, {}}, failed{"failed_layers", "1", 1, {}};
  FieldArray resultant{"membrane_force", "N/m", 3, {}};
  for (int j = 0; j < p.n; ++j)
    for (int i = 0; i < p.n; ++i) {
      const int a = j * np + i;
      s.quads.push_back({a, a + 1, a + 1 + np, a + np});
      const double xc = -0.5 * p.side_m + (i + 0.5) * h, yc = -0.5 * p.side_m + (j + 0.5) * h;
      const double r = std::sqrt(xc * xc + yc * yc);
      const double d = std::exp(-(r / p.damage_radius_m) * (r / p.damage_radius_m));
      damage.values.push_back(d);
      failed.values.push_back(std::floor(6.0 * d));
      resultant.values.insert(resultant.values.end(), {1e5 * d, -2e5 * d, 3e4 * xc});
      s.eroded.push_back(r < p.hole_radius_m ? 1 : 0);
    }
  s.point_fields = {disp, vel};
  s.cell_fields = {damage, failed, resultant};
  return s;
}

struct GridSpec {
  int nx = 24, ny = 24, nz = 40;
  double cell_m = 0.005;
  double radius_m = 0.035, z0_m = 0.004, length_m = 0.127; ///< gelatin cylinder on the z axis
};

inline GridFrame synthetic_grid(const GridSpec& g = {}) {
  GridFrame f;
  f.cells = {g.nx, g.ny, g.nz};
  f.spacing = {g.cell_m, g.cell_m, g.cell_m};
  f.origin = {-0.5 * g.nx * g.cell_m, -0.5 * g.ny * g.cell_m, -0.05};
  const std::size_t nc = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  FieldArray vf{"vf_gelatin", "1", 1, {}}, vv{"vf_void", "1", 1, {}};
  FieldArray rho{"density", "kg/m^3", 1, {}}, p{"pressure", "Pa", 1, {}};
  vf.values.reserve(nc);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = f.origin[0] + (i + 0.5) * g.cell_m, y = f.origin[1] + (j + 0.5) * g.cell_m;
        const double z = f.origin[2] + (k + 0.5) * g.cell_m;
        const bool in =
            x * x + y * y < g.radius_m * g.radius_m && z > g.z0_m && z < g.z0_m + g.length_m;
        vf.values.push_back(in ? 1.0 : 0.0);
        vv.values.push_back(in ? 0.0 : 1.0);
        rho.values.push_back(in ? 950.0 : 0.0);
        p.values.push_back(in ? 1e6 * (1.0 + 0.01 * k) : 0.0);
      }
  FieldArray v{"velocity", "m/s", 3, {}};
  const std::size_t npts = static_cast<std::size_t>(g.nx + 1) * (g.ny + 1) * (g.nz + 1);
  v.values.reserve(3 * npts);
  for (std::size_t n = 0; n < npts; ++n)
    v.values.insert(v.values.end(), {0.0, 0.0, -117.0 + 1e-3 * n});
  f.cell_fields = {vf, vv, rho, p};
  f.point_fields = {v};
  return f;
}

inline Frame synthetic_frame(double time_s = 2.5e-4, bool with_grid = true) {
  Frame f;
  f.time = time_s;
  f.cycle = static_cast<long long>(time_s * 1e7);
  f.shell = synthetic_plate();
  if (with_grid) f.grid = synthetic_grid();
  return f;
}

/// Frame `k` of a synthetic run with known per-frame values (the history tests): time k * 5e-5 s,
/// the plate dented by k mm (so displacement z of the centre node is -k mm) and damage_mean of
/// element e set to history_damage(k, e).
inline double history_damage(int k, int element) {
  return 0.01 * k * k + 1e-4 * element;
}
inline Frame history_frame(int k, bool with_grid = false) {
  Frame f;
  f.time = 5e-5 * k;
  f.cycle = 10 * k;
  PlateSpec p;
  p.n = 10;
  p.dent_m = 1e-3 * k;
  p.hole_radius_m = 0;
  f.shell = synthetic_plate(p);
  auto& damage = f.shell->cell_fields[0].values;
  for (std::size_t e = 0; e < damage.size(); ++e)
    damage[e] = history_damage(k, static_cast<int>(e));
  if (with_grid) {
    GridSpec g;
    g.nx = g.ny = 6;
    g.nz = 8;
    g.cell_m = 0.02;
    f.grid = synthetic_grid(g);
  }
  return f;
}

} // namespace si::test
