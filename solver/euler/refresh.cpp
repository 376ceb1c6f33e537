// The refresh after the remap: round-off debris, volume closure, mixed-cell relaxation, nodal
// masses and the active bricks (and whether the cycle runs threaded).
#include "euler/euler_solver.hpp"
#include "euler/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace si::euler {

using detail::kPure;

void EulerSolver::compute_nodal_mass() {
  const int nx = grid_.cells[0], ny = grid_.cells[1], nz = grid_.cells[2];
#pragma omp parallel for schedule(static) if (par_)
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        double s = 0;
        for (int ck = k - 1; ck <= k; ++ck) {
          if (ck < 0 || ck >= nz) continue;
          for (int cj = j - 1; cj <= j; ++cj) {
            if (cj < 0 || cj >= ny) continue;
            for (int ci = i - 1; ci <= i; ++ci) {
              if (ci < 0 || ci >= nx) continue;
              const std::size_t c = grid_.index(ci, cj, ck);
              for (int m : massive_) s += st_.mass(m)[c];
            }
          }
        }
        st_.node_mass()[node_index(i, j, k)] = 0.125 * s;
      }
}

void EulerSolver::update_active(bool whole_grid) {
  // A brick holds material when one of its cells has mass (debris is gone by now: masses are
  // exactly 0 or above the debris threshold). After a cycle only active bricks can: material
  // moves less than a cell a cycle and the halo spans at least 2 cells.
  occupied_.assign(act_.num_bricks(), 0);
  std::vector<std::size_t> all;
  if (whole_grid) {
    all.resize(act_.num_bricks());
    for (std::size_t b = 0; b < all.size(); ++b) all[b] = b;
  }
  const std::span<const std::size_t> scan =
      whole_grid ? std::span<const std::size_t>(all) : act_.active_list();
  const auto nb = act_.bricks();
  // One flag per brick, each written by one iteration: the same for any thread count.
#pragma omp parallel for schedule(static) if (par_)
  for (std::size_t q = 0; q < scan.size(); ++q) {
    const std::size_t b = scan[q];
    const int bx = static_cast<int>(b % nb[0]), by = static_cast<int>((b / nb[0]) % nb[1]),
              bz = static_cast<int>(b / (static_cast<std::size_t>(nb[0]) * nb[1]));
    const auto [i0, i1] = act_.cells_of(0, bx);
    const auto [j0, j1] = act_.cells_of(1, by);
    const auto [k0, k1] = act_.cells_of(2, bz);
    bool any = false;
    for (int k = k0; k < k1 && !any; ++k)
      for (int j = j0; j < j1 && !any; ++j)
        for (int i = i0; i < i1 && !any; ++i) {
          const std::size_t c = grid_.index(i, j, k);
          for (int m : massive_) any = any || st_.mass(m)[c] > 0.0;
        }
    occupied_[b] = any ? 1 : 0;
  }
  was_active_.assign(act_.mask().begin(), act_.mask().end());
  if (opt_.sparse)
    act_.set_occupied(occupied_);
  else
    act_.set_all();
  // Bricks that left the set: their node work arrays go back to zero (a neighbour reads them).
  for (std::size_t b = 0; b < was_active_.size(); ++b)
    if (was_active_[b] && !act_.active(b)) clear_node_work(b);
  update_parallel();
}

void EulerSolver::clear_node_work(std::size_t b) {
  const auto nb = act_.bricks();
  const int bx = static_cast<int>(b % nb[0]), by = static_cast<int>((b / nb[0]) % nb[1]),
            bz = static_cast<int>(b / (static_cast<std::size_t>(nb[0]) * nb[1]));
  const auto [i0, i1] = act_.nodes_of(0, bx);
  const auto [j0, j1] = act_.nodes_of(1, by);
  const auto [k0, k1] = act_.nodes_of(2, bz);
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        const std::size_t nd = node_index(i, j, k);
        dke_[nd] = unew_[0][nd] = unew_[1][nd] = unew_[2][nd] = 0.0;
      }
}

void EulerSolver::relax_mixed_cells() {
  // A material with mass sharing a cell with void cannot hold positive pressure against it:
  // it expands into the void (free expansion, internal energy kept) until its pressure is zero
  // or the void is gone. Without this, a compressed pocket at a free surface would push for ever.
  if (mat_[filler_].kind != MaterialKind::empty) return;
  const int fl = filler_;
  act_.for_rows(Along::cell, Along::cell, Along::cell, par_, [&](int k, int j, int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      const std::size_t c = grid_.index(i, j, k);
      double vv = st_.volume(fl)[c];
      if (!(vv > kPure * v0_)) continue;
      for (int m : massive_) {
        const double mm = st_.mass(m)[c], v = st_.volume(m)[c];
        if (!(mm > 0.0) || !(v > 0.0) || !(vv > 0.0)) continue;
        const double e = st_.energy(m)[c] / mm;
        const double rho = mm / v;
        if (eos_pressure_raw(mat_[m], rho, e) <= 0.0) continue;
        double lo = mm / (v + vv), hi = rho;
        double vnew;
        if (eos_pressure_raw(mat_[m], lo, e) >= 0.0) {
          vnew = v + vv;
        } else {
          for (int it = 0; it < 50; ++it) {
            const double mid = 0.5 * (lo + hi);
            if (eos_pressure_raw(mat_[m], mid, e) > 0.0)
              hi = mid;
            else
              lo = mid;
          }
          vnew = std::min(mm / hi, v + vv);
        }
        vv -= vnew - v;
        st_.volume(m)[c] = vnew;
      }
      st_.volume(fl)[c] = std::max(vv, 0.0);
    }
  });
}

void EulerSolver::refresh() {
  const auto corner = corner_offsets();
  const auto ux = st_.velocity(0), uy = st_.velocity(1), uz = st_.velocity(2);
  const auto nmass = st_.node_mass();
  // 1. Debris: a material whose mass is round-off (|m| <= 1e-13 of a full cell's, left when a
  //    cell drained through both faces of a sweep) but which still holds volume, energy or a
  //    sign-flipped mass would get an arbitrary density; it is removed and its mass, energy and
  //    momentum are booked (Totals::debris_*, discarded_momentum_N_s) so the balances close.
  // 2. Volumes close to the cell volume (round-off of the sweeps, clipped negative void).
  const auto [k0, k1] = act_.planes(Along::cell);
  const int nb = nm_ + 4; // per plane: mass per material, 3 momentum, energy
  double* debris_plane = plane_sums();
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
  act_.for_planes(k0, k1, par_, [&](int k) {
    double* sum = debris_plane + static_cast<std::size_t>(k - k0) * nb;
    act_.rows(k, Along::cell, Along::cell, Along::cell, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        for (int m : massive_) {
          const double mm = st_.mass(m)[c];
          if (!(std::abs(mm) <= debris_mass_) ||
              (mm == 0.0 && st_.volume(m)[c] == 0.0 && st_.energy(m)[c] == 0.0))
            continue;
          sum[m] += mm;
          sum[nm_ + 3] += st_.energy(m)[c];
          for (int a = 0; a < 8; ++a) {
            const std::size_t nd = node_index(i, j, k) + corner[a];
            const double w = 0.125 * mm;
            sum[nm_] += w * ux[nd], sum[nm_ + 1] += w * uy[nd], sum[nm_ + 2] += w * uz[nd];
            sum[nm_ + 3] += 0.5 * w * (ux[nd] * ux[nd] + uy[nd] * uy[nd] + uz[nd] * uz[nd]);
          }
          if (has_void) st_.volume(filler_)[c] += std::max(st_.volume(m)[c], 0.0);
          st_.mass(m)[c] = st_.energy(m)[c] = st_.volume(m)[c] = 0.0;
        }
        double v = 0;
        for (int m = 0; m < nm_; ++m) {
          if (st_.volume(m)[c] < 0.0 && !(st_.mass(m)[c] > 0.0)) st_.volume(m)[c] = 0.0;
          v += st_.volume(m)[c];
        }
        if (v > 0.0 && v != v0_) {
          const double s = v0_ / v;
          for (int m = 0; m < nm_; ++m) st_.volume(m)[c] *= s;
        }
      }
    });
  });
  std::vector<double> debris(nb, 0.0);
  add_plane_sums(k1 - k0, nb, debris.data());
  for (int m = 0; m < nm_; ++m) totals_.debris_mass_kg[m] += debris[m];
  for (int d = 0; d < 3; ++d) totals_.discarded_momentum_N_s[d] += debris[nm_ + d];
  totals_.debris_energy_J += debris[nm_ + 3];
  relax_mixed_cells();
  // Nodal masses from the cells (removes the sweeps' round-off), then the new active bricks.
  refresh_nodal_mass();
  update_active(false);
}

void EulerSolver::refresh_nodal_mass() {
  const auto ux = st_.velocity(0), uy = st_.velocity(1), uz = st_.velocity(2);
  const auto nmass = st_.node_mass();
  // Cells in the order k, j, i and materials innermost (the sum's order is part of the result);
  // interior nodes without the bounds per cell.
  const int nx = grid_.cells[0], ny = grid_.cells[1], nz = grid_.cells[2];
  const std::size_t oy = static_cast<std::size_t>(nx), oz = oy * static_cast<std::size_t>(ny);
  std::vector<const double*> mp;
  for (int m : massive_) mp.push_back(st_.mass(m).data());
  const int nmm = static_cast<int>(mp.size());
  const auto node_mass = [&](std::size_t c000, const int* lo, const int* hi) {
    double s = 0;
    for (int ck = lo[2]; ck <= hi[2]; ++ck)
      for (int cj = lo[1]; cj <= hi[1]; ++cj)
        for (int ci = lo[0]; ci <= hi[0]; ++ci) {
          const std::size_t c = c000 + ci + oy * cj + oz * ck;
          for (int q = 0; q < nmm; ++q) s += mp[q][c];
        }
    return s;
  };
  // One material with mass (gelatin and void, the usual case): its array without the loop.
  const double* const m0 = nmm == 1 ? mp[0] : nullptr;
  const auto node_mass_1 = [&](std::size_t c000) {
    double s = 0;
    for (int ck = 0; ck <= 1; ++ck)
      for (int cj = 0; cj <= 1; ++cj)
        for (int ci = 0; ci <= 1; ++ci) s += m0[c000 + ci + oy * cj + oz * ck];
    return s;
  };
  act_.for_rows(Along::node, Along::node, Along::node, par_, [&](int k, int j, int i0, int i1) {
    const bool inner_row = j > 0 && j < ny && k > 0 && k < nz;
    const std::size_t nd0 = node_index(0, j, k);
    for (int i = i0; i < i1; ++i) {
      // c000 may wrap on the grid's faces (unsigned); only the cells within the bounds are read.
      const std::size_t c000 = static_cast<std::size_t>(i - 1) + oy * (j - 1) + oz * (k - 1);
      double s;
      if (inner_row && i > 0 && i < nx) {
        constexpr int lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
        s = m0 != nullptr ? node_mass_1(c000) : node_mass(c000, lo, hi);
      } else {
        const int lo[3] = {i == 0 ? 1 : 0, j == 0 ? 1 : 0, k == 0 ? 1 : 0};
        const int hi[3] = {i >= nx ? 0 : 1, j >= ny ? 0 : 1, k >= nz ? 0 : 1};
        s = node_mass(c000, lo, hi);
      }
      const std::size_t nd = nd0 + i;
      nmass[nd] = 0.125 * s;
      if (!(nmass[nd] > tiny_mass_)) ux[nd] = uy[nd] = uz[nd] = 0.0;
    }
  });
}

void EulerSolver::update_parallel() {
  // Threads only pay off on some work (a barrier costs microseconds; results are the same either
  // way because every kernel is a gather): the cells of the active bricks, over 2 planes or more.
  const auto [k0, k1] = act_.planes(Along::cell);
  par_ = act_.active_cells() >= std::max(opt_.parallel_min_cells, 1LL) && (k1 - k0) >= 2;
}

} // namespace si::euler
