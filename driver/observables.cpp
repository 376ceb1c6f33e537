#include "driver/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace si::driver {

RigidPlateMetrics rigid_plate_metrics(const History& h) {
  RigidPlateMetrics m;
  const auto* tn = h.find("t_N");
  const auto* pn = h.find("P_N");
  const auto* fn = h.find("F_N");
  const auto* imp = h.find("impulse");
  const auto* ee = h.find("energy_error_rel");
  if (!tn || !pn || h.rows() == 0) return m;
  double sum = 0, w = 0;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    const double t = tn->values[i], p = pn->values[i];
    if (p > m.peak_P_N) m.peak_P_N = p, m.peak_t_N = t;
    if (i > 0 && t >= 0.25 && t <= 0.75) {
      const double dt = t - tn->values[i - 1];
      sum += p * dt;
      w += dt;
    }
    if (fn && fn->values[i] > 0.2) m.load_end_t_N = t;
  }
  m.plateau_P_N = w > 0 ? sum / w : 0;
  if (imp) {
    // impulse / (m V0) = nondimensional impulse / 2 with F_N = F / (0.5 rho V^2 A) integrated
    // over t_N (the m V0 of the theory: m = rho0 A l).
    double i_n = 0;
    for (std::size_t i = 1; i < h.rows(); ++i)
      i_n += fn->values[i] * (tn->values[i] - tn->values[i - 1]);
    m.impulse_ratio = 0.5 * i_n;
  }
  if (ee) m.energy_error_rel = ee->values.back();
  return m;
}

HoleStats hole_stats(std::span<const CrackCluster> clusters) {
  // A cluster that touches a symmetry plane holds its images (elements, area); one that does
  // not stands for `copies` clusters of the whole target.
  HoleStats h;
  for (const CrackCluster& c : clusters) {
    h.clusters += c.copies;
    h.area_m2 += c.area_m2 * static_cast<double>(c.copies);
    if (c.elements > h.largest_elements ||
        (c.elements == h.largest_elements && c.area_m2 > h.largest_m2))
      h.largest_elements = c.elements, h.largest_m2 = c.area_m2;
  }
  return h;
}

HoleStats eroded_clusters(const shell::ShellSolver& s, std::array<bool, 2> planes) {
  // The statistics use no angles: any fibre direction will do.
  const std::vector<std::array<double, 3>> fibre(s.num_elements(), {1.0, 0.0, 0.0});
  return hole_stats(crack_clusters(
      {s.initial_x(), s.initial_y(), s.initial_z(), s.quads(), fibre, s.state().eroded(), planes}));
}

namespace {

/// Height of the back-face reference per grid column: the z of the element whose centroid is
/// nearest in x, y among those whose x-y box holds the column centre (eroded ones included, so
/// a hole still has a face); NaN where no element covers the column. `intact`: per column, 1
/// where that element is not eroded.
std::vector<double> column_surface(const CoupledModel& m, std::vector<std::uint8_t>& intact) {
  const GridSpec& grid = m.grid;
  const int nx = grid.cells[0], ny = grid.cells[1];
  const double h = grid.spacing[0];
  std::vector<double> zs(static_cast<std::size_t>(nx) * ny,
                         std::numeric_limits<double>::quiet_NaN());
  std::vector<double> best(zs.size(), std::numeric_limits<double>::infinity());
  intact.assign(zs.size(), 0);
  const auto& s = *m.shell;
  for (std::size_t e = 0; e < s.num_elements(); ++e) {
    const auto& q = s.quads()[e];
    const auto sx = s.state().x(), sy = s.state().y(), sz = s.state().z();
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30, cx = 0, cy = 0, cz = 0;
    for (int n : q) {
      x0 = std::min(x0, sx[n]), x1 = std::max(x1, sx[n]);
      y0 = std::min(y0, sy[n]), y1 = std::max(y1, sy[n]);
      cx += 0.25 * sx[n], cy += 0.25 * sy[n], cz += 0.25 * sz[n];
    }
    const int i0 = std::max(0, static_cast<int>(std::ceil((x0 - grid.origin[0]) / h - 0.5)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((x1 - grid.origin[0]) / h - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((y0 - grid.origin[1]) / h - 0.5)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((y1 - grid.origin[1]) / h - 0.5)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double px = grid.origin[0] + (i + 0.5) * h, py = grid.origin[1] + (j + 0.5) * h;
        const double d2 = (px - cx) * (px - cx) + (py - cy) * (py - cy);
        const std::size_t col_ix = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
        if (!(d2 < best[col_ix])) continue;
        best[col_ix] = d2, zs[col_ix] = cz;
        intact[col_ix] = s.state().eroded()[e] ? 0 : 1;
      }
  }
  return zs;
}

/// Mean z-velocity of cell (i, j, k): the average of its 8 nodes.
double cell_uz(const euler::EulerSolver& s, int i, int j, int k) {
  const auto uz = s.velocity(2);
  double u = 0;
  for (int c = 0; c < 8; ++c) u += uz[s.node_index(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))];
  return 0.125 * u;
}

} // namespace

GelatinState gelatin_state(const CoupledModel& md, double thickness_m) {
  const GridSpec& grid = md.grid;
  const int nx = grid.cells[0];
  const double h = grid.spacing[0];
  std::vector<std::uint8_t> intact;
  const std::vector<double> zs = column_surface(md, intact);
  const double off = 0.5 * thickness_m + h;
  const auto m = md.euler->mass(0);
  GelatinState g;
  // Only the active bricks can hold mass; rows() walks them in the dense order, so the sums take
  // the same terms in the same order as a loop over the whole grid.
  const euler::BrickSet& act = md.euler->active();
  const auto [k0, k1] = act.planes(euler::Along::cell);
  for (int k = k0; k < k1; ++k) {
    const double zc = grid.origin[2] + (k + 0.5) * h;
    act.rows(
        k, euler::Along::cell, euler::Along::cell, euler::Along::cell, [&](int j, int i0, int i1) {
          for (int i = i0; i < i1; ++i) {
            const double mc = m[grid.index(i, j, k)];
            if (mc == 0) continue;
            const std::size_t col = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
            const double z = zs[col];
            const double p = -mc * cell_uz(*md.euler, i, j, k);   // toward the target (-z) positive
            const bool beyond = std::isfinite(z) && zc < z - off; // NaN: no element covers it
            if (beyond) g.beyond_kg += mc, g.beyond_p += p;
            if (beyond && zc < z - off - h && intact[col]) g.leaked_kg += mc;
            if (beyond && p > 0)
              g.through_kg += mc, g.through_p += p;
            else if (p > 0)
              g.toward_p += p;
          }
        });
  }
  return g;
}

std::array<double, 3> boundary_layer_mass(const CoupledModel& md) {
  const GridSpec& grid = md.grid;
  const int nx = grid.cells[0], ny = grid.cells[1], nz = grid.cells[2];
  const auto m = md.euler->mass(0);
  double bottom = 0, all = 0, pb = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const bool lat = (i == 0 && !md.planes[0]) || (j == 0 && !md.planes[1]) || i == nx - 1 ||
                         j == ny - 1 || k == nz - 1;
        if (!lat && k != 0) continue;
        const double mc = m[grid.index(i, j, k)];
        all += mc;
        if (k == 0 && mc > 0) bottom += mc, pb -= mc * cell_uz(*md.euler, i, j, k);
      }
  return {bottom, all, pb};
}

std::array<double, 3> whole_target(const CoupledModel& m, const std::array<double, 3>& v) {
  return {m.planes[0] ? 0.0 : m.sf * v[0], m.planes[1] ? 0.0 : m.sf * v[1], m.sf * v[2]};
}

double node_reaction(const CoupledModel& m, int n, const std::array<double, 3>& dir) {
  if (n < 0) return 0;
  const std::size_t i = static_cast<std::size_t>(n);
  const auto& s = *m.shell;
  // Support and spring forces on the node (one of the two is zero on an edge node).
  std::array<double, 3> r{};
  const auto& st = s.state();
  for (int d = 0; d < 3; ++d) r[d] = st.reactions()[3 * i + d] + st.spring_forces()[3 * i + d];
  for (int a = 0; a < 2; ++a) {
    if (!m.planes[a] || !on_symmetry_plane(a == 0 ? s.initial_x()[i] : s.initial_y()[i])) continue;
    for (int d = 0; d < 3; ++d) r[d] = d == a ? 0.0 : 2.0 * r[d];
  }
  return r[0] * dir[0] + r[1] * dir[1] + r[2] * dir[2];
}

std::array<double, 3> boundary_normal(const shell::ShellSolver& s, int n,
                                      const std::array<bool, 2>& planes) {
  if (n < 0) return {};
  const auto x0 = s.initial_x(), y0 = s.initial_y(), z0 = s.initial_z();
  const auto p = [&](int k) { return std::array<double, 3>{x0[k], y0[k], z0[k]}; };
  std::array<double, 3> c{}, nrm{};
  int count = 0;
  for (const auto& q : s.quads()) {
    if (std::find(q.begin(), q.end(), n) == q.end()) continue;
    const auto a = p(q[0]), b = p(q[1]), cc = p(q[2]), d = p(q[3]);
    const std::array<double, 3> d1{cc[0] - a[0], cc[1] - a[1], cc[2] - a[2]};
    const std::array<double, 3> d2{d[0] - b[0], d[1] - b[1], d[2] - b[2]};
    nrm[0] += d1[1] * d2[2] - d1[2] * d2[1];
    nrm[1] += d1[2] * d2[0] - d1[0] * d2[2];
    nrm[2] += d1[0] * d2[1] - d1[1] * d2[0];
    for (int k = 0; k < 3; ++k) c[k] += 0.25 * (a[k] + b[k] + cc[k] + d[k]);
    ++count;
  }
  if (count == 0) return {};
  const auto unit = [](std::array<double, 3> v) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (auto& e : v) e = l > 0 ? e / l : 0.0;
    return v;
  };
  nrm = unit(nrm);
  const auto xn = p(n);
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) out[k] = xn[k] - c[k] / count;
  const double along = out[0] * nrm[0] + out[1] * nrm[1] + out[2] * nrm[2];
  for (int k = 0; k < 3; ++k) out[k] -= along * nrm[k];
  for (int a = 0; a < 2; ++a)
    if (planes[a] && on_symmetry_plane(xn[a])) out[a] = 0; // the mirror's half cancels it
  return unit(out);
}

std::pair<double, double> erosion_measure_max(const shell::ShellSolver& s) {
  const auto em = s.erosion_measure_max();
  double em_r = 0;
  if (em.second >= 0) {
    double cx = 0, cy = 0, cz = 0;
    const auto x0 = s.initial_x(), y0 = s.initial_y(), z0 = s.initial_z();
    for (int n : s.quads()[static_cast<std::size_t>(em.second)])
      cx += 0.25 * x0[n], cy += 0.25 * y0[n], cz += 0.25 * z0[n];
    em_r = std::sqrt(cx * cx + cy * cy + cz * cz);
  }
  return {em.first, em_r};
}

} // namespace si::driver
