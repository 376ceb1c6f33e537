#include "support_meshing.hpp"

#include "meshing/projectile.hpp"

#include <cmath>
#include <map>

namespace si::meshing::test {

const VolumeMesh& projectile_mesh(double h) {
  static std::map<double, VolumeMesh> cache;
  auto it = cache.find(h);
  if (it == cache.end()) it = cache.emplace(h, make_projectile({}, h)).first;
  return it->second;
}

double grid_integral(const std::vector<double>& f, const GridSpec& g) {
  double s = 0;
  for (double v : f) s += v;
  return s * g.spacing[0] * g.spacing[1] * g.spacing[2];
}

GridSpec grid_around(const ProjectileConfig& p, double h, double shift) {
  GridSpec g;
  const double r = 0.5 * p.diameter_m;
  g.origin = {p.aim_point_m[0] - r - (1 + shift) * h, p.aim_point_m[1] - r - (1 + shift * 0.7) * h,
              p.standoff_m - (1 + shift * 0.3) * h};
  g.spacing = {h, h, h};
  const int across = static_cast<int>(std::ceil(2 * r / h)) + 3;
  g.cells = {across, across, static_cast<int>(std::ceil(p.length_m / h)) + 3};
  return g;
}

} // namespace si::meshing::test
