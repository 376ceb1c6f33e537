// Analytic initial volume fractions (sphere, cylinder) by sub-sampling each cell: the set-ups of
// tests and of the rigid-plate driver without a Gmsh mesh.
#include "euler/euler_solver.hpp"

#include <algorithm>

namespace si::euler {

namespace {
template <class Inside>
std::vector<double> fractions(const GridSpec& g, int samples, Inside inside) {
  std::vector<double> f(g.num_cells(), 0.0);
  const int s = std::max(1, samples);
  const double w = 1.0 / (static_cast<double>(s) * s * s);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) {
        int cnt = 0;
        for (int c = 0; c < s; ++c)
          for (int b = 0; b < s; ++b)
            for (int a = 0; a < s; ++a) {
              const double x = g.origin[0] + (i + (a + 0.5) / s) * g.spacing[0];
              const double y = g.origin[1] + (j + (b + 0.5) / s) * g.spacing[1];
              const double z = g.origin[2] + (k + (c + 0.5) / s) * g.spacing[2];
              cnt += inside(x, y, z) ? 1 : 0;
            }
        f[g.index(i, j, k)] = cnt * w;
      }
  return f;
}
} // namespace

std::vector<double> sphere_fractions(const GridSpec& g, std::array<double, 3> c, double r,
                                     int samples) {
  return fractions(g, samples, [&](double x, double y, double z) {
    const double dx = x - c[0], dy = y - c[1], dz = z - c[2];
    return dx * dx + dy * dy + dz * dz <= r * r;
  });
}

std::vector<double> cylinder_fractions(const GridSpec& g, double x0, double y0, double r, double z0,
                                       double z1, int samples) {
  return fractions(g, samples, [&](double x, double y, double z) {
    const double dx = x - x0, dy = y - y0;
    return dx * dx + dy * dy <= r * r && z >= z0 && z <= z1;
  });
}

} // namespace si::euler
