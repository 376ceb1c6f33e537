// The refresh after the remap: round-off debris, volume closure, mixed-cell relaxation, nodal
// masses and the active box (and whether it runs threaded).
#include "euler/euler_solver.hpp"
#include "euler/kernels.hpp"

#include <algorithm>
#include <cmath>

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

void EulerSolver::update_box() {
  scan_box({0, 0, 0}, grid_.cells);
}

// Material moves less than a cell per cycle, so the new box lies inside the old one.
void EulerSolver::update_box_within() {
  scan_box(lo_, hi_);
}

// Active box = cells with mass inside [from, to), plus the margin.
void EulerSolver::scan_box(std::array<int, 3> from, std::array<int, 3> to) {
  int lo[3] = {grid_.cells[0], grid_.cells[1], grid_.cells[2]}, hi[3] = {-1, -1, -1};
  // Min/max reductions are exact, so the parallel result equals the serial one.
#pragma omp parallel for schedule(static) if (par_) reduction(min : lo[:3]) reduction(max : hi[:3])
  for (int k = from[2]; k < to[2]; ++k)
    for (int j = from[1]; j < to[1]; ++j)
      for (int i = from[0]; i < to[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        bool any = false;
        for (int m : massive_) any = any || st_.mass(m)[c] > 0.0;
        if (!any) continue;
        lo[0] = std::min(lo[0], i), lo[1] = std::min(lo[1], j), lo[2] = std::min(lo[2], k);
        hi[0] = std::max(hi[0], i), hi[1] = std::max(hi[1], j), hi[2] = std::max(hi[2], k);
      }
  if (hi[0] < 0) {
    lo_ = hi_ = {0, 0, 0};
    return;
  }
  const int mg = std::max(2, opt_.active_margin);
  for (int d = 0; d < 3; ++d) {
    lo_[d] = std::max(0, lo[d] - mg);
    hi_[d] = std::min(grid_.cells[d], hi[d] + 1 + mg);
  }
  update_parallel();
}

void EulerSolver::relax_mixed_cells() {
  // A material with mass sharing a cell with void cannot hold positive pressure against it:
  // it expands into the void (free expansion, internal energy kept) until its pressure is zero
  // or the void is gone. Without this, a compressed pocket at a free surface would push for ever.
  if (mat_[filler_].kind != MaterialKind::empty) return;
  const int fl = filler_;
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k < hi_[2]; ++k)
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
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
}

void EulerSolver::refresh() {
  const auto ux = st_.velocity(0), uy = st_.velocity(1), uz = st_.velocity(2);
  const auto nmass = st_.node_mass();
  // 1. Debris: a material whose mass is round-off (|m| <= 1e-13 of a full cell's, left when a
  //    cell drained through both faces of a sweep) but which still holds volume, energy or a
  //    sign-flipped mass would get an arbitrary density; it is removed and its mass, energy and
  //    momentum are booked (Totals::debris_*, discarded_momentum_N_s) so the balances close.
  // 2. Volumes close to the cell volume (round-off of the sweeps, clipped negative void).
  const int k0 = lo_[2], nb = nm_ + 4; // per plane: mass per material, 3 momentum, energy
  double* debris_plane = plane_sums();
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < hi_[2]; ++k) {
    double* sum = debris_plane + static_cast<std::size_t>(k - k0) * nb;
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        for (int m : massive_) {
          const double mm = st_.mass(m)[c];
          if (!(std::abs(mm) <= debris_mass_) ||
              (mm == 0.0 && st_.volume(m)[c] == 0.0 && st_.energy(m)[c] == 0.0))
            continue;
          sum[m] += mm;
          sum[nm_ + 3] += st_.energy(m)[c];
          for (int a = 0; a < 8; ++a) {
            const std::size_t nd = node_index(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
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
  }
  std::vector<double> debris(nb, 0.0);
  add_plane_sums(hi_[2] - k0, nb, debris.data());
  for (int m = 0; m < nm_; ++m) totals_.debris_mass_kg[m] += debris[m];
  for (int d = 0; d < 3; ++d) totals_.discarded_momentum_N_s[d] += debris[nm_ + d];
  totals_.debris_energy_J += debris[nm_ + 3];
  relax_mixed_cells();
  // Nodal masses from the cells (removes the sweeps' round-off), then the new active box.
  const int nx = grid_.cells[0], ny = grid_.cells[1], nz = grid_.cells[2];
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        double s = 0;
        for (int ck = std::max(k - 1, 0); ck <= std::min(k, nz - 1); ++ck)
          for (int cj = std::max(j - 1, 0); cj <= std::min(j, ny - 1); ++cj)
            for (int ci = std::max(i - 1, 0); ci <= std::min(i, nx - 1); ++ci) {
              const std::size_t c = grid_.index(ci, cj, ck);
              for (int m : massive_) s += st_.mass(m)[c];
            }
        const std::size_t nd = node_index(i, j, k);
        nmass[nd] = 0.125 * s;
        if (!(nmass[nd] > tiny_mass_)) ux[nd] = uy[nd] = uz[nd] = 0.0;
      }
  update_box_within();
}

void EulerSolver::update_parallel() {
  // Threads only pay off on boxes of some size (a barrier costs microseconds; results are the
  // same either way because every kernel is a gather).
  const long long cells =
      static_cast<long long>(hi_[0] - lo_[0]) * (hi_[1] - lo_[1]) * (hi_[2] - lo_[2]);
  par_ = cells >= std::max(opt_.parallel_min_cells, 1LL) && (hi_[2] - lo_[2]) >= 2;
}

} // namespace si::euler
