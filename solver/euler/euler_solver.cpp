#include "euler/euler_solver.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace si::euler {
namespace {

constexpr double kPure = 1e-9; // fraction below which a material counts as absent in a cell

inline double van_leer(double a, double b) {
  const double ab = a * b;
  return ab > 0.0 ? 2.0 * ab / (a + b) : 0.0;
}

// Hourglass base vectors of the 8-node hex (local node a = ax + 2 ay + 4 az): xi*eta, eta*zeta,
// zeta*xi, xi*eta*zeta. They are orthogonal to constant and linear fields on a box cell.
constexpr double kGamma[4][8] = {
    {1, -1, -1, 1, 1, -1, -1, 1},
    {1, 1, -1, -1, -1, -1, 1, 1},
    {1, -1, 1, -1, -1, 1, -1, 1},
    {-1, 1, 1, -1, 1, -1, -1, 1},
};

} // namespace

EulerSolver::EulerSolver(const GridSpec& grid, std::vector<MaterialModel> materials,
                         std::array<FaceBc, 6> bc, SolverOptions options)
    : grid_(grid), mat_(std::move(materials)), bc_(bc), opt_(options) {
  nm_ = static_cast<int>(mat_.size());
  if (nm_ < 1) throw std::invalid_argument("EulerSolver: no material");
  for (int d = 0; d < 3; ++d)
    if (grid_.cells[d] < 1 || !(grid_.spacing[d] > 0))
      throw std::invalid_argument("EulerSolver: empty grid");
  filler_ = nm_ - 1;
  for (int m = 0; m < nm_; ++m) {
    if (mat_[m].kind == MaterialKind::empty)
      filler_ = m;
    else
      massive_.push_back(m);
  }
  nc_ = grid_.num_cells();
  const auto nx = static_cast<std::size_t>(grid_.cells[0]);
  const auto ny = static_cast<std::size_t>(grid_.cells[1]);
  const auto nz = static_cast<std::size_t>(grid_.cells[2]);
  nn_ = (nx + 1) * (ny + 1) * (nz + 1);
  nf_ = {(nx + 1) * ny * nz, nx * (ny + 1) * nz, nx * ny * (nz + 1)};
  v0_ = grid_.spacing[0] * grid_.spacing[1] * grid_.spacing[2];
  h_ = std::min({grid_.spacing[0], grid_.spacing[1], grid_.spacing[2]});

  vol_.assign(nm_, std::vector<double>(nc_, 0.0));
  mass_.assign(nm_, std::vector<double>(nc_, 0.0));
  ener_.assign(nm_, std::vector<double>(nc_, 0.0));
  pm_.assign(nm_, std::vector<double>(nc_, 0.0));
  p_.assign(nc_, 0.0);
  ph_.assign(nc_, 0.0);
  q_.assign(nc_, 0.0);
  rho_c_.assign(nc_, 0.0);
  c_c_.assign(nc_, 0.0);
  hg_.assign(24 * nc_, 0.0);
  for (int d = 0; d < 3; ++d) {
    u_[d].assign(nn_, 0.0);
    unew_[d].assign(nn_, 0.0);
    f_[d].assign(nn_, 0.0);
    fhg_[d].assign(nn_, 0.0);
    dvf_[d].assign(nf_[d], 0.0);
  }
  nmass_.assign(nn_, 0.0);
  dke_.assign(nn_, 0.0);
  const std::size_t nfmax = std::max({nf_[0], nf_[1], nf_[2]});
  fv_.assign(nm_, std::vector<double>(nfmax, 0.0));
  fm_.assign(nm_, std::vector<double>(nfmax, 0.0));
  fe_.assign(nm_, std::vector<double>(nfmax, 0.0));
  fmass_.assign(nfmax, 0.0);
  const std::size_t npsi = (nx + 2) * (ny + 2) * (nz + 2);
  for (auto& g : psi_) g.assign(npsi, 0.0);
  // Widest use: refresh()'s debris tallies (mass per material, 3 momentum, energy).
  plane_sum_.assign((static_cast<std::size_t>(std::max({nx, ny, nz})) + 2) * (nm_ + 4), 0.0);
  totals_.outflow_mass_kg.assign(nm_, 0.0);
  totals_.debris_mass_kg.assign(nm_, 0.0);
  double rho_min = std::numeric_limits<double>::infinity();
  for (int m : massive_) rho_min = std::min(rho_min, mat_[m].rho0_kg_m3);
  if (!std::isfinite(rho_min) || rho_min <= 0) rho_min = 1.0;
  tiny_mass_ = 1e-10 * rho_min * v0_ / 8.0;
  // Far below any physical trace, far above the round-off a drained cell leaves (~1e-16 m).
  debris_mass_ = 1e-13 * rho_min * v0_;
}

std::size_t EulerSolver::memory_bytes() const {
  std::size_t n = 0;
  auto add = [&n](const std::vector<double>& v) { n += v.capacity() * sizeof(double); };
  for (int m = 0; m < nm_; ++m) {
    add(vol_[m]);
    add(mass_[m]);
    add(ener_[m]);
    add(pm_[m]);
    add(fv_[m]);
    add(fm_[m]);
    add(fe_[m]);
  }
  add(p_), add(ph_), add(q_), add(rho_c_), add(c_c_), add(hg_), add(nmass_), add(dke_);
  add(fmass_), add(plane_sum_);
  for (int d = 0; d < 3; ++d) add(u_[d]), add(unew_[d]), add(f_[d]), add(fhg_[d]), add(dvf_[d]);
  for (const auto& g : psi_) add(g);
  return n;
}

// ------------------------------------------------------------------------------------ set-up
void EulerSolver::set_material(std::size_t c, int m, double fraction, double rho, double e) {
  vol_[m][c] = fraction * v0_;
  mass_[m][c] = mat_[m].kind == MaterialKind::empty ? 0.0 : fraction * v0_ * rho;
  ener_[m][c] = mass_[m][c] * e;
}

void EulerSolver::fill_void() {
  for (std::size_t c = 0; c < nc_; ++c) {
    double v = 0;
    for (int m = 0; m < nm_; ++m)
      if (m != filler_) v += vol_[m][c];
    if (v > v0_) {
      // Over-full cell (overlapping set-up): scale down the others so volumes close.
      for (int m = 0; m < nm_; ++m)
        if (m != filler_) {
          const double s = v0_ / v;
          vol_[m][c] *= s;
        }
      v = v0_;
    }
    const double rest = v0_ - v;
    if (mat_[filler_].kind == MaterialKind::empty) {
      vol_[filler_][c] = rest;
    } else if (vol_[filler_][c] <= 0 && rest > 0) {
      throw std::invalid_argument("fill_void: no void material and an unfilled cell");
    }
  }
}

void EulerSolver::set_node_velocity(std::size_t n, double ux, double uy, double uz) {
  u_[0][n] = ux, u_[1][n] = uy, u_[2][n] = uz;
}

void EulerSolver::set_velocity_where_mass(double ux, double uy, double uz) {
  compute_nodal_mass();
  for (std::size_t n = 0; n < nn_; ++n)
    if (nmass_[n] > tiny_mass_) set_node_velocity(n, ux, uy, uz);
}

void EulerSolver::initialise() {
  compute_nodal_mass();
  update_box();
  const std::array<double, 3> before = momentum();
  for (std::size_t n = 0; n < nn_; ++n)
    if (!(nmass_[n] > tiny_mass_)) u_[0][n] = u_[1][n] = u_[2][n] = 0.0;
  apply_velocity_bc(false);
  const std::array<double, 3> after = momentum();
  totals_ = Totals{};
  totals_.outflow_mass_kg.assign(nm_, 0.0);
  totals_.debris_mass_kg.assign(nm_, 0.0);
  for (int d = 0; d < 3; ++d) {
    totals_.initial_momentum_N_s[d] = before[d];
    totals_.discarded_momentum_N_s[d] = before[d] - after[d];
  }
  cell_pass();
  dt_initial_ = dt_next_;
  initialised_ = true;
}

// ------------------------------------------------------------------------------------ errors
void EulerSolver::fail(std::size_t c, int m, const std::string& cause) const {
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const int i = static_cast<int>(c % nx), j = static_cast<int>((c / nx) % ny),
            k = static_cast<int>(c / (static_cast<std::size_t>(nx) * ny));
  std::ostringstream s;
  s.precision(6);
  s << "Euler cell (" << i << "," << j << "," << k << ")";
  if (m >= 0) s << ", material '" << mat_[m].name << "'";
  s << ", t = " << time_ << " s, cycle " << cycle_ << ": " << cause;
  throw SolverError(s.str());
}

// ------------------------------------------------------------------ deterministic reductions
double* EulerSolver::plane_sums() {
  std::fill(plane_sum_.begin(), plane_sum_.end(), 0.0);
  return plane_sum_.data();
}

void EulerSolver::add_plane_sums(int planes, int width, double* out) const {
  for (int k = 0; k < planes; ++k)
    for (int q = 0; q < width; ++q) out[q] += plane_sum_[static_cast<std::size_t>(k) * width + q];
}

// ------------------------------------------------------------------------------ refresh parts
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
              for (int m : massive_) s += mass_[m][c];
            }
          }
        }
        nmass_[node_index(i, j, k)] = 0.125 * s;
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
        for (int m : massive_) any = any || mass_[m][c] > 0.0;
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

void EulerSolver::apply_velocity_bc(bool tally) {
  // Zero normal velocity on walls and symmetry planes. With `tally`, the momentum removed is
  // the impulse the wall takes and its kinetic energy leaves through the boundary.
  const int n[3] = {grid_.cells[0], grid_.cells[1], grid_.cells[2]};
  for (int f = 0; f < 6; ++f) {
    if (bc_[f] != FaceBc::wall) continue;
    const int d = f / 2;
    const int a = (f % 2 == 0) ? 0 : n[d];
    const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    double imp = 0, ke = 0;
    for (int t2 = 0; t2 <= n[d2]; ++t2)
      for (int t1 = 0; t1 <= n[d1]; ++t1) {
        int ijk[3];
        ijk[d] = a, ijk[d1] = t1, ijk[d2] = t2;
        const std::size_t nd = node_index(ijk[0], ijk[1], ijk[2]);
        const double un = u_[d][nd];
        if (un == 0.0) continue;
        imp += nmass_[nd] * un;
        ke += 0.5 * nmass_[nd] * un * un;
        u_[d][nd] = 0.0;
      }
    // At set-up (no tally) the removed momentum is counted as discarded by initialise().
    if (tally) {
      totals_.wall_impulse_N_s[d] += imp;
      totals_.face_impulse_z_N_s[f] += imp;
      totals_.boundary_energy_J += ke;
    }
  }
}

// --------------------------------------------------------------------------------- cell pass
void EulerSolver::cell_pass() {
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double h = h_;
  const double hgl2 = std::cbrt(v0_) * std::cbrt(v0_);
  const double q1 = opt_.q_quadratic, q2 = opt_.q_linear, qh = opt_.hourglass;
  const int k0 = lo_[2], k1 = hi_[2];
  std::vector<double> dt_plane(static_cast<std::size_t>(std::max(k1 - k0, 0)),
                               std::numeric_limits<double>::infinity());
  std::vector<std::size_t> dt_cell(dt_plane.size(), 0);
  std::vector<long long> err_cell(static_cast<std::size_t>(std::max(k1 - k0, 0)), -1);
  std::vector<int> err_mat(err_cell.size(), -1), err_code(err_cell.size(), 0);
  double* hg_plane = plane_sums();

#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k) {
    double hg_power = 0;
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        double vsum = 0, msum = 0, pv = 0, c2max = 0;
        for (int m = 0; m < nm_; ++m) vsum += vol_[m][c];
        for (int m : massive_) {
          const double mm = mass_[m][c];
          pm_[m][c] = 0.0;
          if (mm == 0.0) continue;
          const double vv = vol_[m][c];
          if (!(vv > 0.0) && std::abs(mm) <= tiny_mass_) continue; // round-off debris
          const double rho = mm / vv;
          if (!(mm > 0.0) || !(vv > 0.0) || !std::isfinite(rho)) {
            if (err_cell[k - k0] < 0) {
              err_cell[k - k0] = static_cast<long long>(c);
              err_mat[k - k0] = m;
              err_code[k - k0] = !std::isfinite(rho) || std::isnan(mm) ? 1 : 2;
            }
            continue;
          }
          const EosState st = eos_evaluate(mat_[m], rho, ener_[m][c] / mm);
          pm_[m][c] = st.p;
          pv += vv * st.p;
          c2max = std::max(c2max, st.c2);
          msum += mm;
        }
        double* hg = &hg_[24 * c];
        if (!(msum > 0.0)) {
          p_[c] = q_[c] = rho_c_[c] = c_c_[c] = 0.0;
          for (int a = 0; a < 24; ++a) hg[a] = 0.0;
          continue;
        }
        const double p = pv / vsum;
        const double rho_c = msum / vsum;
        const double cs = std::sqrt(c2max);
        // Corner velocities, local node a = ax + 2 ay + 4 az.
        double ux[8], uy[8], uz[8];
        for (int a = 0; a < 8; ++a) {
          const std::size_t nd = node_index(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
          ux[a] = u_[0][nd], uy[a] = u_[1][nd], uz[a] = u_[2][nd];
        }
        const double dudx =
            ((ux[1] + ux[3] + ux[5] + ux[7]) - (ux[0] + ux[2] + ux[4] + ux[6])) / (4.0 * dx);
        const double dvdy =
            ((uy[2] + uy[3] + uy[6] + uy[7]) - (uy[0] + uy[1] + uy[4] + uy[5])) / (4.0 * dy);
        const double dwdz =
            ((uz[4] + uz[5] + uz[6] + uz[7]) - (uz[0] + uz[1] + uz[2] + uz[3])) / (4.0 * dz);
        const double div = dudx + dvdy + dwdz;
        if (!std::isfinite(div)) {
          if (err_cell[k - k0] < 0) {
            err_cell[k - k0] = static_cast<long long>(c);
            err_code[k - k0] = 3;
          }
          continue;
        }
        const double q = div < 0.0 ? rho_c * h * (q1 * h * div * div - q2 * cs * div) : 0.0;
        double um[3] = {0, 0, 0};
        for (int a = 0; a < 8; ++a) um[0] += ux[a], um[1] += uy[a], um[2] += uz[a];
        const double speed = 0.125 * std::sqrt(um[0] * um[0] + um[1] * um[1] + um[2] * um[2]);
        const double qd = div < 0.0 ? (q2 * cs + q1 * h * (-div)) : 0.0;
        const double dtc = h / (qd + std::sqrt(qd * qd + c2max) + speed);
        if (dtc < dt_plane[k - k0]) dt_plane[k - k0] = dtc, dt_cell[k - k0] = c;
        p_[c] = p;
        q_[c] = q;
        rho_c_[c] = rho_c;
        c_c_[c] = cs;
        // Hourglass resistance as corner forces (both force passes of the cycle reuse them).
        const double qhg = 0.25 * qh * rho_c * cs * hgl2;
        double g[4][3];
        for (int al = 0; al < 4; ++al) {
          double gx = 0, gy = 0, gz = 0;
          for (int a = 0; a < 8; ++a) {
            gx += kGamma[al][a] * ux[a];
            gy += kGamma[al][a] * uy[a];
            gz += kGamma[al][a] * uz[a];
          }
          g[al][0] = qhg * gx, g[al][1] = qhg * gy, g[al][2] = qhg * gz;
          hg_power += qhg * (gx * gx + gy * gy + gz * gz);
        }
        for (int a = 0; a < 8; ++a)
          for (int d = 0; d < 3; ++d)
            hg[3 * a + d] = kGamma[0][a] * g[0][d] + kGamma[1][a] * g[1][d] +
                            kGamma[2][a] * g[2][d] + kGamma[3][a] * g[3][d];
      }
    hg_plane[k - k0] = hg_power;
  }
  for (std::size_t kk = 0; kk < err_cell.size(); ++kk)
    if (err_cell[kk] >= 0) {
      const char* cause = err_code[kk] == 1   ? "non-finite density (NaN)"
                          : err_code[kk] == 2 ? "negative or zero density/volume"
                                              : "non-finite velocity (NaN)";
      fail(static_cast<std::size_t>(err_cell[kk]), err_mat[kk], cause);
    }
  hg_power_ = 0;
  add_plane_sums(k1 - k0, 1, &hg_power_);
  double dtmin = std::numeric_limits<double>::infinity();
  for (std::size_t kk = 0; kk < dt_plane.size(); ++kk)
    if (dt_plane[kk] < dtmin) dtmin = dt_plane[kk], dt_cell_ = dt_cell[kk];
  dt_next_ = std::isfinite(dtmin) ? opt_.dt_safety * dtmin : 0.0;
  (void)nx, (void)ny;
}

// ----------------------------------------------------------------------------- lagrange step
void EulerSolver::nodal_forces(const std::vector<double>& pcell, bool gather_hourglass) {
  // The hourglass corner forces do not change within a cycle: the first call gathers them into
  // fhg_, the second reuses the nodal sums (one 192 B/cell stream fewer).
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double area[3] = {dy * dz, dx * dz, dx * dy};
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k) {
    // The node's cells in the box: b in [b0, b1] per direction (no tests in the inner loops).
    const int z0 = k - 1 < lo_[2] ? 1 : 0, z1 = k >= hi_[2] ? 0 : 1;
    for (int j = lo_[1]; j <= hi_[1]; ++j) {
      const int y0 = j - 1 < lo_[1] ? 1 : 0, y1 = j >= hi_[1] ? 0 : 1;
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const int x0 = i - 1 < lo_[0] ? 1 : 0, x1 = i >= hi_[0] ? 0 : 1;
        double fx = 0, fy = 0, fz = 0, hx = 0, hy = 0, hz = 0;
        for (int bz = z0; bz <= z1; ++bz)
          for (int by = y0; by <= y1; ++by)
            for (int bx = x0; bx <= x1; ++bx) {
              const std::size_t c = grid_.index(i - 1 + bx, j - 1 + by, k - 1 + bz);
              if (rho_c_[c] == 0.0) continue;
              const double s = 0.25 * (pcell[c] + q_[c]);
              fx += (bx == 0 ? s : -s) * area[0];
              fy += (by == 0 ? s : -s) * area[1];
              fz += (bz == 0 ? s : -s) * area[2];
              if (gather_hourglass) {
                // The node is corner (1-bx, 1-by, 1-bz) of this cell.
                const int a = (1 - bx) + 2 * (1 - by) + 4 * (1 - bz);
                const double* hg = &hg_[24 * c + 3 * a];
                hx -= hg[0], hy -= hg[1], hz -= hg[2];
              }
            }
        const std::size_t nd = node_index(i, j, k);
        if (gather_hourglass) fhg_[0][nd] = hx, fhg_[1][nd] = hy, fhg_[2][nd] = hz;
        f_[0][nd] = fx + fhg_[0][nd], f_[1][nd] = fy + fhg_[1][nd], f_[2][nd] = fz + fhg_[2][nd];
      }
    }
  }
}

void EulerSolver::kick(double dt) {
  // unew = u + dt F / M (massless nodes stay at rest).
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const std::size_t nd = node_index(i, j, k);
        const double m = nmass_[nd];
        for (int d = 0; d < 3; ++d)
          unew_[d][nd] = m > tiny_mass_ ? u_[d][nd] + dt * f_[d][nd] / m : 0.0;
      }
  // Walls and symmetry planes: zero normal velocity.
  const int n[3] = {grid_.cells[0], grid_.cells[1], grid_.cells[2]};
  for (int f = 0; f < 6; ++f) {
    if (bc_[f] != FaceBc::wall) continue;
    const int d = f / 2, a = (f % 2 == 0) ? 0 : n[d];
    if ((f % 2 == 0 && lo_[d] != 0) || (f % 2 == 1 && hi_[d] != n[d])) continue;
    const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    for (int t2 = lo_[d2]; t2 <= hi_[d2]; ++t2)
      for (int t1 = lo_[d1]; t1 <= hi_[d1]; ++t1) {
        int ijk[3];
        ijk[d] = a, ijk[d1] = t1, ijk[d2] = t2;
        unew_[d][node_index(ijk[0], ijk[1], ijk[2])] = 0.0;
      }
  }
}

void EulerSolver::face_fluxes(bool average, double dt) {
  // Face volume flux = dt x area x face-mean normal velocity of unew (or of (u + unew)/2).
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double area[3] = {dy * dz, dx * dz, dx * dy};
  // One pass over the planes for the three directions (one parallel region, not three).
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int d = 0; d < 3; ++d) {
      if (d != 2 && k == hi_[2]) continue;
      const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      const std::size_t fd0 = static_cast<std::size_t>(nx + (d == 0)),
                        fd1 = static_cast<std::size_t>(ny + (d == 1));
      const double w = (average ? 0.125 : 0.25) * dt * area[d];
      const auto& u = u_[d];
      const auto& un = unew_[d];
      auto& dv = dvf_[d];
      for (int j = lo_[1]; j < hi_[1] + (d == 1); ++j)
        for (int i = lo_[0]; i < hi_[0] + (d == 0); ++i) {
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
    }
}

void EulerSolver::half_step_pressure() {
  // Predictor: the cell pressure after half a step of compression (void-first closure; cells
  // with several materials keep p^n).
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  const std::size_t fy0 = static_cast<std::size_t>(nx + 1), fy1 = static_cast<std::size_t>(nx),
                    fz1 = static_cast<std::size_t>(nx) * ny;
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k < hi_[2]; ++k)
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        ph_[c] = p_[c];
        if (rho_c_[c] == 0.0) continue;
        int nmat = 0, last = -1;
        for (int m : massive_)
          if (mass_[m][c] > 0.0) ++nmat, last = m;
        if (nmat != 1) continue;
        const std::size_t fxi =
            static_cast<std::size_t>(i) + fy0 * (j + static_cast<std::size_t>(ny) * k);
        const std::size_t fyi =
            static_cast<std::size_t>(i) + fy1 * (j + static_cast<std::size_t>(ny + 1) * k);
        const double dV = (dvf_[0][fxi + 1] - dvf_[0][fxi]) + (dvf_[1][fyi + fy1] - dvf_[1][fyi]) +
                          (dvf_[2][c + fz1] - dvf_[2][c]);
        double rest = dV, vv = 0;
        if (has_void) {
          vv = vol_[filler_][c];
          if (vv > 0.0 && dV >= -vv) {
            vv += dV;
            rest = 0.0;
          } else if (vv > 0.0) {
            rest = dV + vv;
            vv = 0.0;
          }
        }
        const double vm = vol_[last][c] + rest, mm = mass_[last][c];
        if (!(vm > 0.0)) continue;
        const double e = (ener_[last][c] - (p_[c] + q_[c]) * dV) / mm;
        const double pm = eos_evaluate(mat_[last], mm / vm, e).p;
        ph_[c] = pm * vm / (vm + vv);
      }
}

void EulerSolver::lagrange_step(double dt) {
  const int nx = grid_.cells[0], ny = grid_.cells[1];
  // Compatible two-stage (RK2-average) update: forces at the half-step pressure, velocities
  // u -> unew, and the cells' volume and energy change with the mean velocity (u + unew) / 2, so
  // the work the nodes receive is exactly the internal energy the cells lose.
  // 1. Predictor: half a step with the forces of p^n.
  nodal_forces(p_, true);
  kick(0.5 * dt);
  face_fluxes(false, 0.5 * dt);
  half_step_pressure();
  // 2. Corrector: forces of p^{n+1/2}, full kick, mean-velocity face fluxes.
  nodal_forces(ph_, false);
  kick(dt);
  face_fluxes(true, dt);
  // The wall reaction is the constraint impulse.
  {
    const int n[3] = {grid_.cells[0], grid_.cells[1], grid_.cells[2]};
    for (int f = 0; f < 6; ++f) {
      if (bc_[f] != FaceBc::wall) continue;
      const int d = f / 2, a = (f % 2 == 0) ? 0 : n[d];
      const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      double imp = 0;
      if ((f % 2 == 0 && lo_[d] == 0) || (f % 2 == 1 && hi_[d] == n[d]))
        for (int t2 = lo_[d2]; t2 <= hi_[d2]; ++t2)
          for (int t1 = lo_[d1]; t1 <= hi_[d1]; ++t1) {
            int ijk[3];
            ijk[d] = a, ijk[d1] = t1, ijk[d2] = t2;
            const std::size_t nd = node_index(ijk[0], ijk[1], ijk[2]);
            // Momentum the fluid would have gained through the wall: the wall's impulse.
            imp += dt * f_[d][nd] + nmass_[nd] * u_[d][nd];
          }
      totals_.wall_impulse_N_s[d] += imp;
      totals_.face_impulse_z_N_s[f] += imp;
    }
  }
  // 4. Cell volume and energy change; the void takes the volume change first (see docs).
  const std::size_t sx = 1, fy0 = static_cast<std::size_t>(nx + 1);
  const std::size_t fy1 = static_cast<std::size_t>(nx), fz1 = static_cast<std::size_t>(nx) * ny;
  const bool has_void = mat_[filler_].kind == MaterialKind::empty;
  const int k0 = lo_[2], k1 = hi_[2];
  double* work_plane = plane_sums(); // viscous work, hourglass power
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k < k1; ++k) {
    double visc = 0, hgw = 0;
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (rho_c_[c] != 0.0) {
          // Hourglass work with the mean velocity (u + unew) / 2.
          const double* hg = &hg_[24 * c];
          for (int a = 0; a < 8; ++a) {
            const std::size_t nd = node_index(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
            hgw += 0.5 * (hg[3 * a] * (u_[0][nd] + unew_[0][nd]) +
                          hg[3 * a + 1] * (u_[1][nd] + unew_[1][nd]) +
                          hg[3 * a + 2] * (u_[2][nd] + unew_[2][nd]));
          }
        }
        const std::size_t fxi =
            static_cast<std::size_t>(i) + fy0 * (j + static_cast<std::size_t>(ny) * k);
        const std::size_t fyi =
            static_cast<std::size_t>(i) + fy1 * (j + static_cast<std::size_t>(ny + 1) * k);
        const std::size_t fzi = c;
        const double dV = (dvf_[0][fxi + sx] - dvf_[0][fxi]) + (dvf_[1][fyi + fy1] - dvf_[1][fyi]) +
                          (dvf_[2][fzi + fz1] - dvf_[2][fzi]);
        if (dV == 0.0) continue;
        double rest = dV;
        if (has_void) {
          const double vv = vol_[filler_][c];
          if (vv > 0.0 && dV >= -vv) {
            vol_[filler_][c] = vv + dV;
            rest = 0.0;
          } else if (vv > 0.0) {
            vol_[filler_][c] = 0.0;
            rest = dV + vv;
          }
        }
        if (rho_c_[c] == 0.0) {
          // No mass: only void (or nothing) can change volume here.
          if (rest != 0.0 && has_void) vol_[filler_][c] += rest;
          continue;
        }
        // Remaining volume change to the materials with mass; a single material takes it all,
        // several share it by V / K (equal pressure increment).
        int nmat = 0, last = -1;
        for (int m : massive_)
          if (mass_[m][c] > 0.0) ++nmat, last = m;
        // Work of the cell's pressure and viscosity: the same -(p+q) dV the nodes received.
        const double work = -(ph_[c] + q_[c]) * dV;
        visc += -q_[c] * dV;
        if (nmat == 1) {
          vol_[last][c] += rest;
          ener_[last][c] += work;
          continue;
        }
        double wsum = 0, msum = 0, wpart = 0;
        for (int m : massive_) {
          if (!(mass_[m][c] > 0.0)) continue;
          const double rho = mass_[m][c] / vol_[m][c];
          const double c2 = eos_evaluate(mat_[m], rho, ener_[m][c] / mass_[m][c]).c2;
          wsum += vol_[m][c] / (rho * c2);
          msum += mass_[m][c];
        }
        for (int m : massive_) {
          if (!(mass_[m][c] > 0.0)) continue;
          const double rho = mass_[m][c] / vol_[m][c];
          const double c2 = eos_evaluate(mat_[m], rho, ener_[m][c] / mass_[m][c]).c2;
          const double dvm = rest * (vol_[m][c] / (rho * c2)) / wsum;
          vol_[m][c] += dvm;
          const double de = -(pm_[m][c] + q_[c]) * dvm;
          ener_[m][c] += de;
          wpart += de;
        }
        // The rest of the cell work (mixed-cell closure error) goes by mass, so energy closes.
        for (int m : massive_) ener_[m][c] += (work - wpart) * mass_[m][c] / msum;
      }
    work_plane[2 * (k - k0)] = visc, work_plane[2 * (k - k0) + 1] = hgw;
  }
  double work[2] = {0, 0};
  add_plane_sums(k1 - k0, 2, work);
  totals_.viscous_work_J += work[0];
  totals_.hourglass_work_J += dt * work[1];
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const std::size_t nd = node_index(i, j, k);
        for (int d = 0; d < 3; ++d) u_[d][nd] = unew_[d][nd];
      }
}

// ------------------------------------------------------------------------------------- remap
void EulerSolver::remap(double /*dt*/) {
  // Nodes of the box start the sweeps with no remap energy; masses are those of the cells.
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) dke_[node_index(i, j, k)] = 0.0;
  // Alternate the sweep order each cycle so the splitting error does not favour one axis.
  if (cycle_ % 2 == 0) {
    sweep(0), sweep(1), sweep(2);
  } else {
    sweep(2), sweep(1), sweep(0);
  }
  apply_velocity_bc(true);
  deposit_remap_ke();
}

void EulerSolver::sweep(int d) {
  const int n[3] = {grid_.cells[0], grid_.cells[1], grid_.cells[2]};
  const int nx = n[0], ny = n[1];
  const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
  const std::size_t cs[3] = {1, static_cast<std::size_t>(nx),
                             static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)};
  int fd[3] = {n[0], n[1], n[2]};
  fd[d] += 1;
  const std::size_t fs[3] = {1, static_cast<std::size_t>(fd[0]),
                             static_cast<std::size_t>(fd[0]) * static_cast<std::size_t>(fd[1])};
  auto fidx = [&](const int* ijk) {
    return static_cast<std::size_t>(ijk[0]) + fs[1] * ijk[1] + fs[2] * ijk[2];
  };
  auto cidx = [&](const int* ijk) {
    return static_cast<std::size_t>(ijk[0]) + cs[1] * ijk[1] + cs[2] * ijk[2];
  };
  const bool second = opt_.second_order;
  const int nm = nm_;
  const int filler = filler_;
  const auto& dv = dvf_[d];
  constexpr int kMaxMat = 16;
  // Share of a donor's content that leaves through face f (volume flux dvol out of the donor)
  // when it also drains through its other d face in this sweep: the two shares add up to 1, so
  // no material volume goes negative.
  auto drain_share = [&](std::size_t f, double dvol) {
    const double dv_other = dv[dvol > 0 ? f - fs[d] : f + fs[d]];
    const double other_out = dvol > 0 ? std::max(-dv_other, 0.0) : std::max(dv_other, 0.0);
    return std::abs(dvol) / (std::abs(dvol) + other_out);
  };

  // ---- 1. material fluxes through the faces normal to d
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k < hi_[2] + (d == 2); ++k)
    for (int j = lo_[1]; j < hi_[1] + (d == 1); ++j)
      for (int i = lo_[0]; i < hi_[0] + (d == 0); ++i) {
        const int ijk[3] = {i, j, k};
        const std::size_t f = fidx(ijk);
        for (int m = 0; m < nm; ++m) fv_[m][f] = fm_[m][f] = fe_[m][f] = 0.0;
        fmass_[f] = 0.0;
        const double dvol = dv[f];
        if (dvol == 0.0) continue;
        const int a = ijk[d];
        const double adv = std::abs(dvol), sgn = dvol > 0 ? 1.0 : -1.0;
        double fvm[kMaxMat];
        if (a == 0 || a == n[d]) {
          const FaceBc b = bc_[2 * d + (a == 0 ? 0 : 1)];
          if (b == FaceBc::wall) continue;
          int cijk[3] = {i, j, k};
          if (a == n[d]) cijk[d] -= 1;
          const std::size_t ci = cidx(cijk);
          const bool outward = (a == 0) ? dvol < 0 : dvol > 0;
          double vc = 0;
          for (int m = 0; m < nm; ++m) vc += vol_[m][ci];
          // Only outward flow has a donor (inward at a == 0 the "other" face would be a = -1).
          const double share = outward ? drain_share(f, dvol) : 1.0;
          double fmsum = 0;
          for (int m = 0; m < nm; ++m) {
            bool all = false;
            if (outward) {
              fvm[m] = adv * vol_[m][ci] / vc;
              if (fvm[m] >= share * vol_[m][ci]) fvm[m] = share * vol_[m][ci], all = true;
            } else {
              fvm[m] = (m == filler) ? adv : 0.0;
            }
            fv_[m][f] = sgn * fvm[m];
            if (mat_[m].kind != MaterialKind::empty && vol_[m][ci] > 0.0 && fvm[m] > 0.0 &&
                mass_[m][ci] > 0.0) {
              const double fmv =
                  sgn * (all ? share * mass_[m][ci] : fvm[m] * mass_[m][ci] / vol_[m][ci]);
              fm_[m][f] = fmv;
              fe_[m][f] = all ? sgn * share * ener_[m][ci] : fmv * ener_[m][ci] / mass_[m][ci];
              fmsum += fmv;
            }
          }
          fmass_[f] = fmsum;
          continue;
        }
        // Interior face: donor D upstream, acceptor A downstream, U upstream of the donor.
        int dijk[3] = {i, j, k};
        if (dvol > 0) dijk[d] -= 1;
        const std::size_t D = cidx(dijk);
        const std::size_t A = dvol > 0 ? cidx(ijk) : D - cs[d];
        const int au = dvol > 0 ? dijk[d] - 1 : dijk[d] + 1;
        const bool has_u = au >= 0 && au < n[d];
        const std::size_t U = has_u ? (dvol > 0 ? D - cs[d] : D + cs[d]) : D;
        double VD = 0, VA = 0, VU = 0;
        for (int m = 0; m < nm; ++m) VD += vol_[m][D], VA += vol_[m][A], VU += vol_[m][U];
        double sum = 0;
        for (int m = 0; m < nm; ++m) {
          fvm[m] = 0.0;
          if (m == filler) continue;
          const double vd = vol_[m][D];
          if (vd <= kPure * VD) continue;
          const double aD = vd / VD;
          if (aD >= 1.0 - kPure) {
            fvm[m] = adv;
            sum += adv;
            continue;
          }
          // Hirt-Nichols donor-acceptor: when the interface lies across the flow (its normal
          // along d) the downwind fraction decides what leaves first, which keeps it sharp.
          const double aA = vol_[m][A] / VA, aU = vol_[m][U] / VU;
          const double gd = std::abs(aA - aU);
          double gt = 0;
          for (int t : {d1, d2}) {
            int p[3] = {dijk[0], dijk[1], dijk[2]}, q[3] = {dijk[0], dijk[1], dijk[2]};
            p[t] = std::min(p[t] + 1, n[t] - 1);
            q[t] = std::max(q[t] - 1, 0);
            const std::size_t cp = cidx(p), cq = cidx(q);
            double vp = 0, vq = 0;
            for (int mm = 0; mm < nm; ++mm) vp += vol_[mm][cp], vq += vol_[mm][cq];
            gt = std::max(gt, std::abs(vol_[m][cp] / vp - vol_[m][cq] / vq));
          }
          const double aAD = gd >= gt ? aA : aD;
          const double cf = std::max((1.0 - aAD) * adv - (1.0 - aD) * VD, 0.0);
          fvm[m] = std::min(aAD * adv + cf, vd);
          sum += fvm[m];
        }
        if (sum > adv) {
          const double s = adv / sum;
          for (int m = 0; m < nm; ++m) fvm[m] *= s;
          sum = adv;
        }
        fvm[filler] = std::max(adv - sum, 0.0);
        const double nu = std::min(adv / VD, 1.0);
        const double share = drain_share(f, dvol);
        double fmsum = 0;
        for (int m = 0; m < nm; ++m) {
          const double md = mass_[m][D], vd = vol_[m][D];
          bool all = false;
          if (fvm[m] >= share * vd) {
            fvm[m] = share * vd;
            all = true;
          }
          fv_[m][f] = sgn * fvm[m];
          if (mat_[m].kind == MaterialKind::empty || fvm[m] <= 0.0) continue;
          if (!(md > 0.0) || !(vd > 0.0)) continue;
          if (all) {
            // The material leaves the donor (through this face, or through both faces in
            // the shares of their volume fluxes): mass and energy go in the same shares as
            // the volume, so what stays behind is round-off, which refresh() removes.
            fm_[m][f] = sgn * share * md;
            fe_[m][f] = sgn * share * ener_[m][D];
            fmsum += sgn * share * md;
            continue;
          }
          double rho_f = md / vd, e_f = ener_[m][D] / md;
          if (second && has_u && vol_[m][U] >= (1.0 - 1e-6) * VU &&
              vol_[m][A] >= (1.0 - 1e-6) * VA && vd >= (1.0 - 1e-6) * VD && mass_[m][U] > 0 &&
              mass_[m][A] > 0) {
            const double rD = rho_f, rU = mass_[m][U] / vol_[m][U], rA = mass_[m][A] / vol_[m][A];
            const double eD = e_f, eU = ener_[m][U] / mass_[m][U], eA = ener_[m][A] / mass_[m][A];
            rho_f = rD + 0.5 * van_leer(rD - rU, rA - rD) * (1.0 - nu);
            e_f = eD + 0.5 * van_leer(eD - eU, eA - eD) * (1.0 - nu);
          }
          double fmv = fvm[m] * rho_f, fev = fmv * e_f;
          if (fmv >= share * md) {
            // The reconstructed density would take more than the donor's share of its mass.
            fmv = share * md, fev = share * ener_[m][D];
          }
          fm_[m][f] = sgn * fmv;
          fe_[m][f] = sgn * fev;
          fmsum += sgn * fmv;
        }
        fmass_[f] = fmsum;
      }

  // ---- 2. boundary tallies (serial, deterministic)
  for (int side = 0; side < 2; ++side) {
    if (bc_[2 * d + side] != FaceBc::outflow) continue;
    const int a = side == 0 ? 0 : n[d];
    if ((side == 0 && lo_[d] != 0) || (side == 1 && hi_[d] != n[d])) continue;
    for (int t2 = lo_[d2]; t2 < hi_[d2]; ++t2)
      for (int t1 = lo_[d1]; t1 < hi_[d1]; ++t1) {
        int ijk[3];
        ijk[d] = a, ijk[d1] = t1, ijk[d2] = t2;
        const std::size_t f = fidx(ijk);
        const double s = side == 0 ? -1.0 : 1.0; // outward sign
        for (int m = 0; m < nm; ++m) {
          totals_.outflow_mass_kg[m] += s * fm_[m][f];
          totals_.boundary_energy_J += s * fe_[m][f];
        }
      }
  }

  // ---- 3. cell update
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k < hi_[2]; ++k)
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const int ijk[3] = {i, j, k};
        const std::size_t c = cidx(ijk), fl = fidx(ijk), fh = fl + fs[d];
        for (int m = 0; m < nm; ++m) {
          vol_[m][c] += fv_[m][fl] - fv_[m][fh];
          if (mat_[m].kind == MaterialKind::empty) continue;
          mass_[m][c] += fm_[m][fl] - fm_[m][fh];
          ener_[m][c] += fe_[m][fl] - fe_[m][fh];
        }
      }

  // ---- 4. node-centred mass and momentum fluxes. The node's control volume spans from the
  // centre of the cell below to the centre of the cell above in d; its faces carry
  // (phi_low + phi_high) / 8 from each of the (up to) four transverse cells, which keeps the
  // nodal masses equal to the 1/8 sums of the new cell masses.
  int pd[3] = {n[0] + 1, n[1] + 1, n[2] + 1};
  pd[d] += 1;
  const std::size_t ps[3] = {1, static_cast<std::size_t>(pd[0]),
                             static_cast<std::size_t>(pd[0]) * static_cast<std::size_t>(pd[1])};
  const std::size_t ns[3] = {1, static_cast<std::size_t>(n[0] + 1),
                             static_cast<std::size_t>(n[0] + 1) *
                                 static_cast<std::size_t>(n[1] + 1)};
  auto& psi = psi_[0];
  auto& gx = psi_[1];
  auto& gy = psi_[2];
  auto& gz = psi_[3];
  auto& gk = psi_[4];
  const double tiny = tiny_mass_;
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2] + (d == 2); ++k)
    for (int j = lo_[1]; j <= hi_[1] + (d == 1); ++j)
      for (int i = lo_[0]; i <= hi_[0] + (d == 0); ++i) {
        const int pijk[3] = {i, j, k};
        const std::size_t pidx = static_cast<std::size_t>(i) + ps[1] * j + ps[2] * k;
        const int p = pijk[d];
        // Mass flux through this node-CV face (between node p-1 and node p).
        double s = 0;
        const bool low_b = p == 0, high_b = p == n[d] + 1;
        const int col = low_b ? 0 : (high_b ? n[d] - 1 : p - 1);
        if (col >= lo_[d] && col < hi_[d]) {
          for (int b2 = -1; b2 <= 0; ++b2) {
            const int c2 = pijk[d2] + b2;
            if (c2 < lo_[d2] || c2 >= hi_[d2]) continue;
            for (int b1 = -1; b1 <= 0; ++b1) {
              const int c1 = pijk[d1] + b1;
              if (c1 < lo_[d1] || c1 >= hi_[d1]) continue;
              int fijk[3];
              fijk[d1] = c1, fijk[d2] = c2;
              if (low_b) {
                fijk[d] = 0;
                s += 0.25 * fmass_[fidx(fijk)];
              } else if (high_b) {
                fijk[d] = n[d];
                s += 0.25 * fmass_[fidx(fijk)];
              } else {
                fijk[d] = col;
                const std::size_t fl = fidx(fijk);
                s += 0.125 * (fmass_[fl] + fmass_[fl + fs[d]]);
              }
            }
          }
        }
        psi[pidx] = s;
        if (s == 0.0) {
          gx[pidx] = gy[pidx] = gz[pidx] = gk[pidx] = 0.0;
          continue;
        }
        // Upwind node velocity, van Leer limited (first order next to massless nodes/edges).
        int nijk[3] = {i, j, k};
        const int up = s > 0 ? (low_b ? 0 : p - 1) : (high_b ? n[d] : p);
        nijk[d] = up;
        const std::size_t nup = node_index(nijk[0], nijk[1], nijk[2]);
        double uf[3] = {u_[0][nup], u_[1][nup], u_[2][nup]};
        if (second && !low_b && !high_b) {
          const int dn = s > 0 ? p : p - 1;
          const int uu = s > 0 ? p - 2 : p + 1;
          if (uu >= lo_[d] && uu <= hi_[d] && dn >= lo_[d] && dn <= hi_[d]) {
            const std::size_t ndn = nup + (dn > up ? ns[d] : -ns[d]);
            const std::size_t nuu = nup + (uu > up ? ns[d] : -ns[d]);
            const double mu = nmass_[nup];
            if (mu > tiny && nmass_[ndn] > tiny && nmass_[nuu] > tiny) {
              const double nu = std::min(std::abs(s) / mu, 1.0);
              for (int c = 0; c < 3; ++c) {
                const double a0 = u_[c][nup] - u_[c][nuu], a1 = u_[c][ndn] - u_[c][nup];
                uf[c] = u_[c][nup] + 0.5 * van_leer(a0, a1) * (1.0 - nu);
              }
            }
          }
        }
        gx[pidx] = s * uf[0];
        gy[pidx] = s * uf[1];
        gz[pidx] = s * uf[2];
        gk[pidx] = 0.5 * s * (uf[0] * uf[0] + uf[1] * uf[1] + uf[2] * uf[2]);
      }

  // ---- 5. boundary momentum and kinetic energy tallies (serial)
  for (int side = 0; side < 2; ++side) {
    if (bc_[2 * d + side] != FaceBc::outflow) continue;
    if ((side == 0 && lo_[d] != 0) || (side == 1 && hi_[d] != n[d])) continue;
    const int p = side == 0 ? 0 : n[d] + 1;
    const double s = side == 0 ? -1.0 : 1.0;
    for (int t2 = lo_[d2]; t2 <= hi_[d2]; ++t2)
      for (int t1 = lo_[d1]; t1 <= hi_[d1]; ++t1) {
        int pijk[3];
        pijk[d] = p, pijk[d1] = t1, pijk[d2] = t2;
        const std::size_t pidx =
            static_cast<std::size_t>(pijk[0]) + ps[1] * pijk[1] + ps[2] * pijk[2];
        totals_.outflow_momentum_N_s[0] += s * gx[pidx];
        totals_.outflow_momentum_N_s[1] += s * gy[pidx];
        totals_.outflow_momentum_N_s[2] += s * gz[pidx];
        totals_.boundary_energy_J += s * gk[pidx];
      }
  }

  // ---- 6. node update: new mass and momentum, u = P / M
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const std::size_t nd = node_index(i, j, k);
        const std::size_t pl = static_cast<std::size_t>(i) + ps[1] * j + ps[2] * k;
        const std::size_t pr = pl + ps[d];
        const double m0 = nmass_[nd];
        const double m1 = m0 + psi[pl] - psi[pr];
        const double px = m0 * u_[0][nd] + gx[pl] - gx[pr];
        const double py = m0 * u_[1][nd] + gy[pl] - gy[pr];
        const double pz = m0 * u_[2][nd] + gz[pl] - gz[pr];
        const double ke0 =
            0.5 * m0 * (u_[0][nd] * u_[0][nd] + u_[1][nd] * u_[1][nd] + u_[2][nd] * u_[2][nd]) +
            gk[pl] - gk[pr];
        double vx = 0, vy = 0, vz = 0;
        if (m1 > tiny) {
          vx = px / m1, vy = py / m1, vz = pz / m1;
        }
        // In place: the fluxes above already read every neighbour this node needs.
        u_[0][nd] = vx, u_[1][nd] = vy, u_[2][nd] = vz;
        nmass_[nd] = m1;
        dke_[nd] += ke0 - 0.5 * std::max(m1, 0.0) * (vx * vx + vy * vy + vz * vz);
      }
}

void EulerSolver::deposit_remap_ke() {
  // The momentum remap loses kinetic energy (it averages velocities); optionally it becomes
  // heat in the cells around each node, shared by each cell's share of the nodal mass.
  const int k0 = lo_[2];
  double* ke_plane = plane_sums(); // remap KE loss: all nodes, massless nodes
#pragma omp parallel for schedule(static) if (par_)
  for (int k = k0; k <= hi_[2]; ++k) {
    double total = 0, lost = 0;
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const std::size_t nd = node_index(i, j, k);
        total += dke_[nd];
        if (!(nmass_[nd] > tiny_mass_)) lost += dke_[nd];
      }
    ke_plane[2 * (k - k0)] = total, ke_plane[2 * (k - k0) + 1] = lost;
  }
  double ke[2] = {0, 0};
  add_plane_sums(hi_[2] + 1 - k0, 2, ke);
  totals_.remap_ke_J += ke[0];
  if (!opt_.ke_to_internal) return;
  totals_.remap_ke_lost_J += ke[1];
#pragma omp parallel for schedule(static) if (par_)
  for (int k = lo_[2]; k < hi_[2]; ++k)
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        double mc = 0;
        for (int m : massive_) mc += mass_[m][c];
        if (!(mc > 0.0)) continue;
        double e = 0;
        for (int a = 0; a < 8; ++a) {
          const std::size_t nd = node_index(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
          if (nmass_[nd] > tiny_mass_) e += dke_[nd] * (0.125 * mc) / nmass_[nd];
        }
        for (int m : massive_) ener_[m][c] += e * mass_[m][c] / mc;
      }
}

// ------------------------------------------------------------------------------------ refresh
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
        double vv = vol_[fl][c];
        if (!(vv > kPure * v0_)) continue;
        for (int m : massive_) {
          const double mm = mass_[m][c], v = vol_[m][c];
          if (!(mm > 0.0) || !(v > 0.0) || !(vv > 0.0)) continue;
          const double e = ener_[m][c] / mm;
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
          vol_[m][c] = vnew;
        }
        vol_[fl][c] = std::max(vv, 0.0);
      }
}

void EulerSolver::refresh() {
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
          const double mm = mass_[m][c];
          if (!(std::abs(mm) <= debris_mass_) ||
              (mm == 0.0 && vol_[m][c] == 0.0 && ener_[m][c] == 0.0))
            continue;
          sum[m] += mm;
          sum[nm_ + 3] += ener_[m][c];
          for (int a = 0; a < 8; ++a) {
            const std::size_t nd = node_index(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
            const double w = 0.125 * mm;
            sum[nm_] += w * u_[0][nd], sum[nm_ + 1] += w * u_[1][nd], sum[nm_ + 2] += w * u_[2][nd];
            sum[nm_ + 3] +=
                0.5 * w * (u_[0][nd] * u_[0][nd] + u_[1][nd] * u_[1][nd] + u_[2][nd] * u_[2][nd]);
          }
          if (has_void) vol_[filler_][c] += std::max(vol_[m][c], 0.0);
          mass_[m][c] = ener_[m][c] = vol_[m][c] = 0.0;
        }
        double v = 0;
        for (int m = 0; m < nm_; ++m) {
          if (vol_[m][c] < 0.0 && !(mass_[m][c] > 0.0)) vol_[m][c] = 0.0;
          v += vol_[m][c];
        }
        if (v > 0.0 && v != v0_) {
          const double s = v0_ / v;
          for (int m = 0; m < nm_; ++m) vol_[m][c] *= s;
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
              for (int m : massive_) s += mass_[m][c];
            }
        const std::size_t nd = node_index(i, j, k);
        nmass_[nd] = 0.125 * s;
        if (!(nmass_[nd] > tiny_mass_)) u_[0][nd] = u_[1][nd] = u_[2][nd] = 0.0;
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

// ------------------------------------------------------------------------------------- cycle
void EulerSolver::step(double dt_limit) {
  step(dt_limit, {});
}

void EulerSolver::step(double dt_limit, const std::function<void(Phase)>& after) {
  if (!initialised_) initialise();
  const double dt = std::min(dt_next_, dt_limit);
  if (!(dt_next_ > 0.0) || dt_next_ < opt_.dt_min_fraction * dt_initial_) {
    fail(dt_cell_, -1,
         "time step collapsed to " + std::to_string(dt) + " s (< " +
             std::to_string(opt_.dt_min_fraction) + " x initial " + std::to_string(dt_initial_) +
             " s)");
  }
  lagrange_step(dt);
  if (after) after(Phase::lagrange);
  remap(dt);
  if (after) after(Phase::remap);
  refresh();
  if (after) after(Phase::refresh);
  time_ += dt;
  dt_last_ = dt;
  ++cycle_;
  cell_pass();
}

} // namespace si::euler
