// The cell pass: material pressures (EOS), artificial viscosity, hourglass corner forces and the
// stable step of every cell in the active bricks, from the cell state and the nodal velocities.
#include "euler/euler_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace si::euler {
namespace {

// Hourglass base vectors of the 8-node hex (local node a = ax + 2 ay + 4 az): xi*eta, eta*zeta,
// zeta*xi, xi*eta*zeta. They are orthogonal to constant and linear fields on a box cell.
constexpr double kGamma[4][8] = {
    {1, -1, -1, 1, 1, -1, -1, 1},
    {1, 1, -1, -1, -1, -1, 1, 1},
    {1, -1, 1, -1, -1, 1, -1, 1},
    {-1, 1, 1, -1, 1, -1, -1, 1},
};

// Velocity divergence of a box cell from its corner velocities.
double divergence(const double* ux, const double* uy, const double* uz, double dx, double dy,
                  double dz) {
  const double dudx =
      ((ux[1] + ux[3] + ux[5] + ux[7]) - (ux[0] + ux[2] + ux[4] + ux[6])) / (4.0 * dx);
  const double dvdy =
      ((uy[2] + uy[3] + uy[6] + uy[7]) - (uy[0] + uy[1] + uy[4] + uy[5])) / (4.0 * dy);
  const double dwdz =
      ((uz[4] + uz[5] + uz[6] + uz[7]) - (uz[0] + uz[1] + uz[2] + uz[3])) / (4.0 * dz);
  return dudx + dvdy + dwdz;
}

// Hourglass resistance as corner forces hg (8 corners x 3; both force passes of the cycle reuse
// them), with coefficient qhg; adds the cell's hourglass power to `power`, mode by mode.
void hourglass_forces(const double* ux, const double* uy, const double* uz, double qhg, double* hg,
                      double& power) {
  double g[4][3];
  for (int al = 0; al < 4; ++al) {
    double gx = 0, gy = 0, gz = 0;
    for (int a = 0; a < 8; ++a) {
      gx += kGamma[al][a] * ux[a];
      gy += kGamma[al][a] * uy[a];
      gz += kGamma[al][a] * uz[a];
    }
    g[al][0] = qhg * gx, g[al][1] = qhg * gy, g[al][2] = qhg * gz;
    power += qhg * (gx * gx + gy * gy + gz * gz);
  }
  for (int a = 0; a < 8; ++a)
    for (int d = 0; d < 3; ++d)
      hg[3 * a + d] = kGamma[0][a] * g[0][d] + kGamma[1][a] * g[1][d] + kGamma[2][a] * g[2][d] +
                      kGamma[3][a] * g[3][d];
}

const char* error_cause(int code) {
  return code == 1   ? "non-finite density (NaN)"
         : code == 2 ? "negative or zero density/volume"
                     : "non-finite velocity (NaN)";
}

} // namespace

void EulerSolver::cell_pass() {
  const auto corner = corner_offsets();
  const double dx = grid_.spacing[0], dy = grid_.spacing[1], dz = grid_.spacing[2];
  const double h = h_;
  const double hgl2 = std::cbrt(v0_) * std::cbrt(v0_);
  const double q1 = opt_.q_quadratic, q2 = opt_.q_linear, qh = opt_.hourglass;
  const auto [k0, k1] = act_.planes(Along::cell);
  std::vector<double> dt_plane(static_cast<std::size_t>(std::max(k1 - k0, 0)),
                               std::numeric_limits<double>::infinity());
  std::vector<std::size_t> dt_cell(dt_plane.size(), 0);
  std::vector<long long> err_cell(static_cast<std::size_t>(std::max(k1 - k0, 0)), -1);
  std::vector<int> err_mat(err_cell.size(), -1), err_code(err_cell.size(), 0);
  double* hg_plane = plane_sums();

  act_.for_planes(k0, k1, par_, [&](int k) {
    double hg_power = 0;
    act_.rows(k, Along::cell, Along::cell, Along::cell, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        double vsum = 0, msum = 0, pv = 0, c2max = 0;
        for (int m = 0; m < nm_; ++m) vsum += st_.volume(m)[c];
        for (int m : massive_) {
          const double mm = st_.mass(m)[c];
          st_.material_pressure(m)[c] = 0.0;
          if (mm == 0.0) continue;
          const double vv = st_.volume(m)[c];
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
          const EosState st = eos_evaluate(mat_[m], rho, st_.energy(m)[c] / mm);
          st_.material_pressure(m)[c] = st.p;
          pv += vv * st.p;
          c2max = std::max(c2max, st.c2);
          msum += mm;
        }
        double* hg = &st_.hourglass()[24 * c];
        if (!(msum > 0.0)) {
          st_.pressure()[c] = st_.viscosity()[c] = st_.density()[c] = st_.sound_speed()[c] = 0.0;
          // Unrolled: most active cells are void, and a 24-word rep stos costs more.
#pragma GCC unroll 24
          for (int a = 0; a < 24; ++a) hg[a] = 0.0;
          continue;
        }
        const double p = pv / vsum;
        const double rho_c = msum / vsum;
        const double cs = std::sqrt(c2max);
        // Corner velocities, local node a = ax + 2 ay + 4 az.
        double ux[8], uy[8], uz[8];
        for (int a = 0; a < 8; ++a) {
          const std::size_t nd = node_index(i, j, k) + corner[a];
          ux[a] = st_.velocity(0)[nd], uy[a] = st_.velocity(1)[nd], uz[a] = st_.velocity(2)[nd];
        }
        const double div = divergence(ux, uy, uz, dx, dy, dz);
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
        st_.pressure()[c] = p;
        st_.viscosity()[c] = q;
        st_.density()[c] = rho_c;
        st_.sound_speed()[c] = cs;
        // Hourglass resistance as corner forces (both force passes of the cycle reuse them).
        hourglass_forces(ux, uy, uz, 0.25 * qh * rho_c * cs * hgl2, hg, hg_power);
      }
    });
    hg_plane[k - k0] = hg_power;
  });
  for (std::size_t kk = 0; kk < err_cell.size(); ++kk)
    if (err_cell[kk] >= 0) {
      fail(static_cast<std::size_t>(err_cell[kk]), err_mat[kk], error_cause(err_code[kk]));
    }
  hg_power_ = 0;
  add_plane_sums(k1 - k0, 1, &hg_power_);
  double dtmin = std::numeric_limits<double>::infinity();
  for (std::size_t kk = 0; kk < dt_plane.size(); ++kk)
    if (dt_plane[kk] < dtmin) dtmin = dt_plane[kk], dt_cell_ = dt_cell[kk];
  dt_next_ = std::isfinite(dtmin) ? opt_.dt_safety * dtmin : 0.0;
}

} // namespace si::euler
