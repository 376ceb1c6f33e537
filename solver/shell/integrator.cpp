// The shell solver's time integration: central-difference update of velocities, rotations and
// positions, the stable step and the kinetic energy (docs/shell.md).
#include "core/error.hpp"
#include "shell/shell_solver.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <string>

namespace si::shell {

namespace {

/// Node arrays of the velocity update.
struct NodeViews {
  double* vel[6]; ///< vx vy vz wx wy wz
  const double *mass, *inertia, *fint, *fext, *fspr;
};

/// Free velocities v(n+1/2) = v(n-1/2) + dt a(n), with mass-proportional damping (c0, c1).
void free_velocities(const NodeViews& nv, long long nn, double dta, double c0, double c1,
                     int nthreads, bool parallel) {
  double* const* vel = nv.vel;
#pragma omp parallel for num_threads(nthreads) if (parallel) schedule(static)
  for (long long n = 0; n < nn; ++n) {
    const double m = nv.mass[n], I = nv.inertia[n];
    if (!(m > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const double f = nv.fext[3 * n + k] + nv.fspr[3 * n + k] - nv.fint[6 * n + k];
      vel[k][n] = (c0 * vel[k][n] + dta * f / m) * c1;
      const double fr = -nv.fint[6 * n + 3 + k];
      vel[3 + k][n] = (c0 * vel[3 + k][n] + dta * fr / I) * c1;
    }
  }
}

} // namespace

double ShellSolver::step(double dt_limit) {
  ShellState& S = state_;
  const std::size_t nn = x0_.size();
  if (!S.started) {
    S.started = true;
    update_springs();
    S.acc.initial_kinetic = kinetic_energy(true);
    S.kinetic_prev = kinetic_energy(false);
  }
  const double dt = std::min(options_.dt_fixed_s > 0.0 ? options_.dt_fixed_s : S.dt_next, dt_limit);
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw SolverError("shell: invalid time step " + std::to_string(dt) +
                      " at t = " + std::to_string(S.time) + " s");
  const double dta = 0.5 * (S.dt_prev + dt);
  const double alpha = options_.mass_damping_per_s;
  const double c0 = 1.0 - 0.5 * alpha * dta, c1 = 1.0 / (1.0 + 0.5 * alpha * dta);
  const int nthreads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  const std::size_t parallel_min = static_cast<std::size_t>(std::max(0, options_.parallel_min));
  const long long nnl = static_cast<long long>(nn);
  const NodeViews nv{
      {S.vx().data(), S.vy().data(), S.vz().data(), S.wx().data(), S.wy().data(), S.wz().data()},
      mass_.data(),
      inertia_.data(),
      S.internal_forces().data(),
      S.external_forces().data(),
      S.spring_forces().data()};
  double* const* vel = nv.vel;

  // Damping dissipation uses the old and new velocities: keep the old ones when damping.
  std::vector<double> vold;
  if (alpha > 0.0) {
    vold.resize(6 * nn);
    for (std::size_t n = 0; n < nn; ++n)
      for (int k = 0; k < 6; ++k) vold[6 * n + k] = vel[k][n];
  }
  free_velocities(nv, nnl, dta, c0, c1, nthreads, nn >= parallel_min);
  if (alpha > 0.0) {
    for (std::size_t n = 0; n < nn; ++n)
      for (int k = 0; k < 6; ++k) {
        const double vm = 0.5 * (vold[6 * n + k] + vel[k][n]);
        S.acc.damping += alpha * (k < 3 ? mass_[n] : inertia_[n]) * vm * vm * dt;
      }
  }

  apply_constraints(dt, dta);
  add_nodal_force_work(dt);
  double *x = S.x().data(), *y = S.y().data(), *z = S.z().data();
  const double *vx = vel[0], *vy = vel[1], *vz = vel[2];
#pragma omp parallel for num_threads(nthreads) if (nn >= parallel_min) schedule(static)
  for (long long n = 0; n < nnl; ++n) {
    x[n] += dt * vx[n];
    y[n] += dt * vy[n];
    z[n] += dt * vz[n];
  }
  S.time += dt;
  ++S.cycle;

  // Spring energy is stored (1/2 F^2 / k) plus plastic dissipation (F_y x slip).
  update_springs();
  compute_forces(dt);
  S.dt_prev = dt;

  if (options_.kinetic_damping) {
    const double ke = kinetic_energy(false);
    if (ke < S.kinetic_prev) {
      S.acc.damping += ke;
      for (int k = 0; k < 6; ++k) std::fill_n(vel[k], nn, 0.0);
      S.kinetic_prev = 0.0;
      // Restart as from rest, v(1/2) = dt/2 a: a full-step restart halves the stability limit.
      S.dt_prev = 0.0;
    } else {
      S.kinetic_prev = ke;
    }
  }
  return dt;
}

void ShellSolver::run_until(double t_end_s, long long max_cycles) {
  long long n = 0;
  while (state_.time < t_end_s * (1.0 - 1e-12) && (max_cycles <= 0 || n < max_cycles)) {
    step();
    ++n;
  }
}

double ShellSolver::kinetic_energy(bool synchronised) const {
  // Central difference conserves 1/2 v(n-1/2).M v(n+1/2) + U(n) exactly for linear systems; the
  // next half-step velocity is predicted from the current forces (constrained DOFs: as they are).
  const ShellState& S = state_;
  const double dta = synchronised && S.started ? 0.5 * (S.dt_prev + S.dt_next) : 0.0;
  const double* vel[6] = {S.vx().data(), S.vy().data(), S.vz().data(),
                          S.wx().data(), S.wy().data(), S.wz().data()};
  const auto fext = S.external_forces(), fspr = S.spring_forces(), fint = S.internal_forces();
  double ke = 0.0;
  for (std::size_t n = 0; n < x0_.size(); ++n) {
    const double m = mass_[n], I = inertia_[n];
    if (!(m > 0.0)) continue;
    for (int k = 0; k < 6; ++k) {
      const double mk = k < 3 ? m : I;
      const double f = (k < 3 ? fext[3 * n + k] + fspr[3 * n + k] : 0.0) - fint[6 * n + k];
      const double vn = (dof_mask_[n] & (1u << k)) ? vel[k][n] : vel[k][n] + dta * f / mk;
      ke += 0.5 * mk * vel[k][n] * vn;
    }
  }
  return ke;
}

void ShellSolver::finish_forces(long long bad, double dtmin) {
  if (bad >= 0)
    throw SolverError("shell element " + std::to_string(bad) +
                      ": inverted or degenerate (area <= 0) at t = " + std::to_string(state_.time) +
                      " s");
  apply_nodal_forces();
  // With every element eroded nothing limits the step: keep the last one.
  if (std::isfinite(dtmin))
    state_.dt_next = options_.dt_safety * dtmin;
  else if (!(state_.dt_next > 0.0))
    state_.dt_next = 1e-6;
}

} // namespace si::shell
