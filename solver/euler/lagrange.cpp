// The Lagrange step: nodal forces, the two-stage velocity update, the face volume fluxes and
// the cells' volume and energy change, with the grid moving with the material (remap.cpp maps
// it back).
#include "euler/euler_solver.hpp"

#include <algorithm>

namespace si::euler {

void EulerSolver::nodal_forces(std::span<const double> pcell, bool gather_hourglass) {
  // The hourglass corner forces do not change within a cycle: the first call gathers them into
  // fhg_, the second reuses the nodal sums (one 192 B/cell stream fewer).
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double area[3] = {dy * dz, dx * dz, dx * dy};
  const int nx = grid_.cells[0], ny = grid_.cells[1], nz = grid_.cells[2];
  const auto [k0, k1] = act_.planes(Along::node);
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k) {
    // The node's cells in the grid: b in [b0, b1] per direction (no tests in the inner loops).
    // Cells of inactive bricks are void (density 0) and add nothing.
    const int z0 = k - 1 < 0 ? 1 : 0, z1 = k >= nz ? 0 : 1;
    act_.rows(k, Along::node, Along::node, Along::node, [&](int j, int i0, int i1) {
      const int y0 = j - 1 < 0 ? 1 : 0, y1 = j >= ny ? 0 : 1;
      for (int i = i0; i < i1; ++i) {
        const int x0 = i - 1 < 0 ? 1 : 0, x1 = i >= nx ? 0 : 1;
        double fx = 0, fy = 0, fz = 0, hx = 0, hy = 0, hz = 0;
        for (int bz = z0; bz <= z1; ++bz)
          for (int by = y0; by <= y1; ++by)
            for (int bx = x0; bx <= x1; ++bx) {
              const std::size_t c = grid_.index(i - 1 + bx, j - 1 + by, k - 1 + bz);
              if (st_.density()[c] == 0.0) continue;
              const double s = 0.25 * (pcell[c] + st_.viscosity()[c]);
              fx += (bx == 0 ? s : -s) * area[0];
              fy += (by == 0 ? s : -s) * area[1];
              fz += (bz == 0 ? s : -s) * area[2];
              if (gather_hourglass) {
                // The node is corner (1-bx, 1-by, 1-bz) of this cell.
                const int a = (1 - bx) + 2 * (1 - by) + 4 * (1 - bz);
                const double* hg = &st_.hourglass()[24 * c + 3 * a];
                hx -= hg[0], hy -= hg[1], hz -= hg[2];
              }
            }
        const std::size_t nd = node_index(i, j, k);
        if (gather_hourglass) fhg_[0][nd] = hx, fhg_[1][nd] = hy, fhg_[2][nd] = hz;
        f_[0][nd] = fx + fhg_[0][nd], f_[1][nd] = fy + fhg_[1][nd], f_[2][nd] = fz + fhg_[2][nd];
      }
    });
  }
}

void EulerSolver::kick(double dt) {
  // unew = u + dt F / M (massless nodes stay at rest).
  const auto [k0, k1] = act_.planes(Along::node);
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k)
    act_.rows(k, Along::node, Along::node, Along::node, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t nd = node_index(i, j, k);
        const double m = st_.node_mass()[nd];
        for (int d = 0; d < 3; ++d)
          unew_[d][nd] = m > tiny_mass_ ? st_.velocity(d)[nd] + dt * f_[d][nd] / m : 0.0;
      }
    });
  stop_at_walls();
}

void EulerSolver::face_fluxes(bool average, double dt) {
  // Face volume flux = dt x area x face-mean normal velocity of unew (or of (u + unew)/2).
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double area[3] = {dy * dz, dx * dz, dx * dy};
  // One pass over the planes for the three directions (one parallel region, not three). Faces
  // are walked closed (Along::face): both faces of every active cell, those on the edge of the
  // active set included.
  const auto [k0, k1] = act_.planes(Along::face);
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k)
    for (int d = 0; d < 3; ++d) {
      const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      const std::size_t fd0 = static_cast<std::size_t>(nx + (d == 0)),
                        fd1 = static_cast<std::size_t>(ny + (d == 1));
      const double w = (average ? 0.125 : 0.25) * dt * area[d];
      const auto u = st_.velocity(d);
      const auto& un = unew_[d];
      const auto dv = st_.face_flux(d);
      const Along ax = d == 0 ? Along::face : Along::cell, ay = d == 1 ? Along::face : Along::cell;
      if (d != 2 && k >= grid_.cells[2]) continue;
      const auto row = [&](int j, int i0, int i1) {
        for (int i = i0; i < i1; ++i) {
          const int ijk[3] = {i, j, k};
          double s = 0;
          for (int b2 = 0; b2 < 2; ++b2)
            for (int b1 = 0; b1 < 2; ++b1) {
              int nijk[3];
              nijk[d] = ijk[d], nijk[d1] = ijk[d1] + b1, nijk[d2] = ijk[d2] + b2;
              const std::size_t nd = node_index(nijk[0], nijk[1], nijk[2]);
              s += average ? u[nd] + un[nd] : un[nd];
            }
          dv[static_cast<std::size_t>(i) + fd0 * (static_cast<std::size_t>(j) + fd1 * k)] = w * s;
        }
      };
      act_.rows(k, d == 2 ? Along::face : Along::cell, ay, ax, row);
    }
}

void EulerSolver::half_step_pressure() {
  // Predictor: the cell pressure after half a step of compression (void-first closure; cells
  // with several materials keep p^n).
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
  const auto [k0, k1] = act_.planes(Along::cell);
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k)
    act_.rows(k, Along::cell, Along::cell, Along::cell, [&](int j, int i0, int i1) {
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

double EulerSolver::volume_change(int i, int j, int k, std::size_t c) const {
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
  // Compatible two-stage (RK2-average) update: forces at the half-step pressure, velocities
  // u -> unew, and the cells' volume and energy change with the mean velocity (u + unew) / 2, so
  // the work the nodes receive is exactly the internal energy the cells lose.
  // 1. Predictor: half a step with the forces of p^n.
  nodal_forces(st_.pressure(), true);
  kick(0.5 * dt);
  face_fluxes(false, 0.5 * dt);
  half_step_pressure();
  // 2. Corrector: forces of p^{n+1/2}, full kick, mean-velocity face fluxes.
  nodal_forces(ph_, false);
  kick(dt);
  face_fluxes(true, dt);
  add_wall_impulse(dt);
  // 4. Cell volume and energy change; the void takes the volume change first (see docs).
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
  const auto [k0, k1] = act_.planes(Along::cell);
  double* work_plane = plane_sums(); // viscous work, hourglass power
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k) {
    double visc = 0, hgw = 0;
    act_.rows(k, Along::cell, Along::cell, Along::cell, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (st_.density()[c] != 0.0) {
          // Hourglass work with the mean velocity (u + unew) / 2.
          const double* hg = &st_.hourglass()[24 * c];
          for (int a = 0; a < 8; ++a) {
            const std::size_t nd = node_index(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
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
  }
  double work[2] = {0, 0};
  add_plane_sums(k1 - k0, 2, work);
  totals_.viscous_work_J += work[0];
  totals_.hourglass_work_J += dt * work[1];
  const auto [n0, n1] = act_.planes(Along::node);
#pragma omp parallel for schedule(static) if (par_)
  for (int k = n0; k < n1; ++k)
    act_.rows(k, Along::node, Along::node, Along::node, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t nd = node_index(i, j, k);
        for (int d = 0; d < 3; ++d) st_.velocity(d)[nd] = unew_[d][nd];
      }
    });
}

} // namespace si::euler
