// The Lagrange step: nodal forces, the two-stage velocity update, the face volume fluxes and
// the cells' volume and energy change, with the grid moving with the material (remap.cpp maps
// it back).
#include "euler/euler_solver.hpp"

#include <algorithm>

namespace si::euler {

namespace {

// One node's force from its 8 cells (order bz, by, bx: the sum's order is part of the result),
// cells (i - 1 + bx, j - 1 + by, k - 1 + bz) at c000 + bx + oy by + oz bz. A cell without mass
// (density 0, also every cell outside the active bricks) adds an exact zero: fx starts at +0
// and a sum of doubles that are not -0 is never -0, so x + (+-0) = x and nothing changes in the
// bits against skipping the cell. That makes the interior loop free of tests.
struct CellsAround {
  const double *p, *q, *rho, *hg;
  double area[3];
};

// The cells b in [lo[a], hi[a]] per axis (fewer on the grid's faces; inlined with the constants
// 0 and 1 for interior nodes, so that loop has no tests).
template <bool Hourglass>
inline void gather_node(const CellsAround& a, std::size_t c000, std::size_t oy, std::size_t oz,
                        const int* lo, const int* hi, double* f, double* h) {
  double fx = 0, fy = 0, fz = 0, hx = 0, hy = 0, hz = 0;
  for (int bz = lo[2]; bz <= hi[2]; ++bz)
    for (int by = lo[1]; by <= hi[1]; ++by)
      for (int bx = lo[0]; bx <= hi[0]; ++bx) {
        const std::size_t c = c000 + bx + oy * by + oz * bz;
        const bool on = a.rho[c] != 0.0;
        const double s = on ? 0.25 * (a.p[c] + a.q[c]) : 0.0;
        fx += (bx == 0 ? s : -s) * a.area[0];
        fy += (by == 0 ? s : -s) * a.area[1];
        fz += (bz == 0 ? s : -s) * a.area[2];
        if constexpr (Hourglass) {
          // The node is corner (1-bx, 1-by, 1-bz) of this cell.
          const int corner = (1 - bx) + 2 * (1 - by) + 4 * (1 - bz);
          const double* g = a.hg + 24 * c + 3 * corner;
          hx -= on ? g[0] : 0.0, hy -= on ? g[1] : 0.0, hz -= on ? g[2] : 0.0;
        }
      }
  f[0] = fx, f[1] = fy, f[2] = fz;
  if constexpr (Hourglass) h[0] = hx, h[1] = hy, h[2] = hz;
}

} // namespace

template <bool Hourglass>
void EulerSolver::forces_and_kick(std::span<const double> pcell, double dt) {
  // Nodal forces, gathered per node over its 8 cells, and the kick unew = u + dt F / M (massless
  // nodes stay at rest) in one pass over the nodes. The hourglass corner forces do not change
  // within a cycle: the first call gathers them into fhg_, the second reuses the nodal sums.
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const CellsAround around{pcell.data(),
                           st_.viscosity().data(),
                           st_.density().data(),
                           st_.hourglass().data(),
                           {dy * dz, dx * dz, dx * dy}};
  const int nx = grid_.cells[0], ny = grid_.cells[1], nz = grid_.cells[2];
  const std::size_t oy = static_cast<std::size_t>(nx), oz = oy * static_cast<std::size_t>(ny);
  const double* const u[3] = {st_.velocity(0).data(), st_.velocity(1).data(),
                              st_.velocity(2).data()};
  const double* const nmass = st_.node_mass().data();
  const double tiny = tiny_mass_;
  const auto store = [&](std::size_t nd, const double* f, const double* h) {
    if constexpr (Hourglass) fhg_[0][nd] = h[0], fhg_[1][nd] = h[1], fhg_[2][nd] = h[2];
    const double m = nmass[nd];
    for (int d = 0; d < 3; ++d) {
      const double fd = f[d] + fhg_[d][nd];
      f_[d][nd] = fd;
      unew_[d][nd] = m > tiny ? u[d][nd] + dt * fd / m : 0.0;
    }
  };
  act_.for_rows(Along::node, Along::node, Along::node, par_, [&](int k, int j, int i0, int i1) {
    double f[3], h[3];
    const std::size_t nd0 = node_index(0, j, k);
    // Nodes on the grid's faces have fewer cells (c000 may wrap: unsigned, only c is used).
    const auto edge = [&](int i) {
      const std::size_t c000 = static_cast<std::size_t>(i - 1) + oy * (j - 1) + oz * (k - 1);
      const int lo[3] = {i == 0 ? 1 : 0, j == 0 ? 1 : 0, k == 0 ? 1 : 0};
      const int hi[3] = {i >= nx ? 0 : 1, j >= ny ? 0 : 1, k >= nz ? 0 : 1};
      gather_node<Hourglass>(around, c000, oy, oz, lo, hi, f, h);
      store(nd0 + i, f, h);
    };
    if (j == 0 || j >= ny || k == 0 || k >= nz) {
      for (int i = i0; i < i1; ++i) edge(i);
      return;
    }
    const int a0 = std::max(i0, 1), a1 = std::min(i1, nx);
    for (int i = i0; i < a0; ++i) edge(i);
    for (int i = a0; i < a1; ++i) {
      const std::size_t c000 = static_cast<std::size_t>(i - 1) + oy * (j - 1) + oz * (k - 1);
      constexpr int lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
      gather_node<Hourglass>(around, c000, oy, oz, lo, hi, f, h);
      store(nd0 + i, f, h);
    }
    for (int i = std::max(a1, i0); i < i1; ++i) edge(i);
  });
  stop_at_walls();
}

namespace {

// Face volume fluxes normal to D of one run of faces (i0..i1 on row j of plane k): dt x area x
// face-mean normal velocity of unew (or of (u + unew) / 2), the face's 4 nodes in the order b2,
// b1 (along (D + 2) % 3, then (D + 1) % 3).
template <int D, bool Average>
void face_row(const double* u, const double* un, double* dv, double w, std::size_t nd,
              std::size_t o1, std::size_t o2, int len) {
  for (int q = 0; q < len; ++q, ++nd) {
    double s = 0;
    const std::size_t at[4] = {nd, nd + o1, nd + o2, nd + o1 + o2};
    for (std::size_t n : at) s += Average ? u[n] + un[n] : un[n];
    dv[q] = w * s;
  }
}

} // namespace

template <bool Average>
void EulerSolver::face_fluxes(double dt) {
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double area[3] = {dy * dz, dx * dz, dx * dy};
  const std::size_t ns[3] = {1, static_cast<std::size_t>(nx + 1),
                             static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1)};
  // One pass over the planes for the three directions (one parallel region, not three). Faces
  // are walked closed (Along::face): both faces of every active cell, those on the edge of the
  // active set included.
  const auto [k0, k1] = act_.planes(Along::face);
  const auto direction = [&]<int D>(int k, int by) {
    constexpr int d1 = (D + 1) % 3, d2 = (D + 2) % 3;
    const std::size_t fd0 = static_cast<std::size_t>(nx + (D == 0)),
                      fd1 = static_cast<std::size_t>(ny + (D == 1));
    const double w = (Average ? 0.125 : 0.25) * dt * area[D];
    const double* u = st_.velocity(D).data();
    const double* un = unew_[D].data();
    double* dv = st_.face_flux(D).data();
    constexpr Along ax = D == 0 ? Along::face : Along::cell,
                    ay = D == 1 ? Along::face : Along::cell,
                    az = D == 2 ? Along::face : Along::cell;
    if (D != 2 && k >= grid_.cells[2]) return;
    act_.rows_of(k, by, az, ay, ax, [&](int j, int i0, int i1) {
      face_row<D, Average>(
          u, un, dv + static_cast<std::size_t>(i0) + fd0 * (static_cast<std::size_t>(j) + fd1 * k),
          w, node_index(i0, j, k), ns[d1], ns[d2], i1 - i0);
    });
  };
  // Over (plane, brick row) pairs, as BrickSet::for_rows: no reduction here.
  act_.for_pairs(k0, k1, par_, [&](int k, int by) {
    direction.template operator()<0>(k, by);
    direction.template operator()<1>(k, by);
    direction.template operator()<2>(k, by);
  });
}

// Inline: called per cell by the predictor and the cell update.
inline double EulerSolver::volume_change(int i, int j, int k, std::size_t c) const {
  // Net Lagrangian volume flux out of cell (i, j, k) = c, its volume change.
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const std::size_t fy0 = static_cast<std::size_t>(nx + 1), fy1 = static_cast<std::size_t>(nx),
                    fz1 = static_cast<std::size_t>(nx) * ny;
  const std::size_t fxi =
      static_cast<std::size_t>(i) + fy0 * (j + static_cast<std::size_t>(ny) * k);
  const std::size_t fyi =
      static_cast<std::size_t>(i) + fy1 * (j + static_cast<std::size_t>(ny + 1) * k);
  const auto fx = st_.face_flux(0), fy = st_.face_flux(1), fz = st_.face_flux(2);
  return (fx[fxi + 1] - fx[fxi]) + (fy[fyi + fy1] - fy[fyi]) + (fz[c + fz1] - fz[c]);
}

void EulerSolver::half_step_pressure() {
  // Predictor: the cell pressure after half a step of compression (void-first closure; cells
  // with several materials keep p^n).
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
  act_.for_rows(Along::cell, Along::cell, Along::cell, par_, [&](int k, int j, int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      const std::size_t c = grid_.index(i, j, k);
      ph_[c] = st_.pressure()[c];
      if (st_.density()[c] == 0.0) continue;
      int nmat = 0, last = -1;
      for (int m : massive_)
        if (st_.mass(m)[c] > 0.0) ++nmat, last = m;
      if (nmat != 1) continue;
      const double dV = volume_change(i, j, k, c);
      double rest = dV, vv = 0;
      if (has_void) {
        vv = st_.volume(filler_)[c];
        if (vv > 0.0 && dV >= -vv) {
          vv += dV;
          rest = 0.0;
        } else if (vv > 0.0) {
          rest = dV + vv;
          vv = 0.0;
        }
      }
      const double vm = st_.volume(last)[c] + rest, mm = st_.mass(last)[c];
      if (!(vm > 0.0)) continue;
      const double e = (st_.energy(last)[c] - (st_.pressure()[c] + st_.viscosity()[c]) * dV) / mm;
      const double pm = eos_evaluate(mat_[last], mm / vm, e).p;
      ph_[c] = pm * vm / (vm + vv);
    }
  });
}

void EulerSolver::share_volume_change(std::size_t c, double rest, double work) {
  // Several materials with mass share the volume change `rest` by V / K (equal pressure
  // increment) and the cell work `work`.
  double wsum = 0, msum = 0, wpart = 0;
  for (int m : massive_) {
    if (!(st_.mass(m)[c] > 0.0)) continue;
    const double rho = st_.mass(m)[c] / st_.volume(m)[c];
    const double c2 = eos_evaluate(mat_[m], rho, st_.energy(m)[c] / st_.mass(m)[c]).c2;
    wsum += st_.volume(m)[c] / (rho * c2);
    msum += st_.mass(m)[c];
  }
  for (int m : massive_) {
    if (!(st_.mass(m)[c] > 0.0)) continue;
    const double rho = st_.mass(m)[c] / st_.volume(m)[c];
    const double c2 = eos_evaluate(mat_[m], rho, st_.energy(m)[c] / st_.mass(m)[c]).c2;
    const double dvm = rest * (st_.volume(m)[c] / (rho * c2)) / wsum;
    st_.volume(m)[c] += dvm;
    const double de = -(st_.material_pressure(m)[c] + st_.viscosity()[c]) * dvm;
    st_.energy(m)[c] += de;
    wpart += de;
  }
  // The rest of the cell work (mixed-cell closure error) goes by mass, so energy closes.
  for (int m : massive_) st_.energy(m)[c] += (work - wpart) * st_.mass(m)[c] / msum;
}

void EulerSolver::lagrange_step(double dt) {
  const auto corner = corner_offsets();
  // Compatible two-stage (RK2-average) update: forces at the half-step pressure, velocities
  // u -> unew, and the cells' volume and energy change with the mean velocity (u + unew) / 2, so
  // the work the nodes receive is exactly the internal energy the cells lose.
  // 1. Predictor: half a step with the forces of p^n.
  forces_and_kick<true>(st_.pressure(), 0.5 * dt);
  face_fluxes<false>(0.5 * dt);
  half_step_pressure();
  // 2. Corrector: forces of p^{n+1/2}, full kick, mean-velocity face fluxes.
  forces_and_kick<false>(ph_, dt);
  face_fluxes<true>(dt);
  add_wall_impulse(dt);
  // 4. Cell volume and energy change; the void takes the volume change first (see docs).
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
  const auto [k0, k1] = act_.planes(Along::cell);
  double* work_plane = plane_sums(); // viscous work, hourglass power
  act_.for_planes(k0, k1, par_, [&](int k) {
    double visc = 0, hgw = 0;
    act_.rows(k, Along::cell, Along::cell, Along::cell, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (st_.density()[c] != 0.0) {
          // Hourglass work with the mean velocity (u + unew) / 2.
          const double* hg = &st_.hourglass()[24 * c];
          for (int a = 0; a < 8; ++a) {
            const std::size_t nd = node_index(i, j, k) + corner[a];
            hgw += 0.5 * (hg[3 * a] * (st_.velocity(0)[nd] + unew_[0][nd]) +
                          hg[3 * a + 1] * (st_.velocity(1)[nd] + unew_[1][nd]) +
                          hg[3 * a + 2] * (st_.velocity(2)[nd] + unew_[2][nd]));
          }
        }
        const double dV = volume_change(i, j, k, c);
        if (dV == 0.0) continue;
        double rest = dV;
        if (has_void) {
          const double vv = st_.volume(filler_)[c];
          if (vv > 0.0 && dV >= -vv) {
            st_.volume(filler_)[c] = vv + dV;
            rest = 0.0;
          } else if (vv > 0.0) {
            st_.volume(filler_)[c] = 0.0;
            rest = dV + vv;
          }
        }
        if (st_.density()[c] == 0.0) {
          // No mass: only void (or nothing) can change volume here.
          if (rest != 0.0 && has_void) st_.volume(filler_)[c] += rest;
          continue;
        }
        // Remaining volume change to the materials with mass; a single material takes it all,
        // several share it by V / K (equal pressure increment).
        int nmat = 0, last = -1;
        for (int m : massive_)
          if (st_.mass(m)[c] > 0.0) ++nmat, last = m;
        // Work of the cell's pressure and viscosity: the same -(p+q) dV the nodes received.
        const double work = -(ph_[c] + st_.viscosity()[c]) * dV;
        visc += -st_.viscosity()[c] * dV;
        if (nmat == 1) {
          st_.volume(last)[c] += rest;
          st_.energy(last)[c] += work;
          continue;
        }
        share_volume_change(c, rest, work);
      }
    });
    work_plane[2 * (k - k0)] = visc, work_plane[2 * (k - k0) + 1] = hgw;
  });
  double work[2] = {0, 0};
  add_plane_sums(k1 - k0, 2, work);
  totals_.viscous_work_J += work[0];
  totals_.hourglass_work_J += dt * work[1];
  act_.for_rows(Along::node, Along::node, Along::node, par_, [&](int k, int j, int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      const std::size_t nd = node_index(i, j, k);
      for (int d = 0; d < 3; ++d) st_.velocity(d)[nd] = unew_[d][nd];
    }
  });
}

// The variants the cycle uses (and the kernel tests call).
template void EulerSolver::forces_and_kick<true>(std::span<const double>, double);
template void EulerSolver::forces_and_kick<false>(std::span<const double>, double);
template void EulerSolver::face_fluxes<true>(double);
template void EulerSolver::face_fluxes<false>(double);

} // namespace si::euler
