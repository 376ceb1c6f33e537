// Boundaries of the shell solver: fixed and prescribed DOFs with their reactions, nodal forces,
// pressure loads (docs/shell.md). Springs: shell_springs.cpp.
#include "core/error.hpp"
#include "shell/shell_solver.hpp"

#include <algorithm>
#include <stdexcept>

namespace si::shell {

namespace {

double curve_value(const std::vector<std::pair<double, double>>& c, double t) {
  if (c.empty()) return 1.0;
  if (t <= c.front().first) return c.front().second;
  for (std::size_t i = 1; i < c.size(); ++i)
    if (t <= c[i].first) {
      const double s = (t - c[i - 1].first) / (c[i].first - c[i - 1].first);
      return c[i - 1].second + s * (c[i].second - c[i - 1].second);
    }
  return c.back().second;
}

/// Mean of the curve over [t0, t1] (exact for the piecewise-linear curve): a prescribed
/// velocity then integrates to exactly the prescribed displacement whatever the step.
double curve_mean(const std::vector<std::pair<double, double>>& c, double t0, double t1) {
  if (c.empty()) return 1.0;
  if (!(t1 > t0)) return curve_value(c, t0);
  std::vector<double> ts{t0};
  for (const auto& p : c)
    if (p.first > t0 && p.first < t1) ts.push_back(p.first);
  ts.push_back(t1);
  double integral = 0.0;
  for (std::size_t i = 1; i < ts.size(); ++i)
    integral += 0.5 * (curve_value(c, ts[i - 1]) + curve_value(c, ts[i])) * (ts[i] - ts[i - 1]);
  return integral / (t1 - t0);
}

} // namespace

void ShellSolver::fix(const std::string& name, std::span<const int> nodes, unsigned mask) {
  prescribe_velocity(name, nodes, mask, {0, 0, 0, 0, 0, 0});
}

void ShellSolver::prescribe_velocity(const std::string& name, std::span<const int> nodes,
                                     unsigned mask, std::array<double, 6> value,
                                     std::vector<std::pair<double, double>> curve) {
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (!(curve[i].first > curve[i - 1].first))
      throw InputError("", 0, name, "velocity curve times must increase");
  FixSet s{name, {nodes.begin(), nodes.end()}, mask & dof_all, value, std::move(curve)};
  for (int n : s.nodes) {
    if (n < 0 || static_cast<std::size_t>(n) >= x0_.size())
      throw InputError("", 0, name, "node index out of range");
    dof_mask_[n] |= s.mask;
    fixed_nodes_.push_back(n);
  }
  std::sort(fixed_nodes_.begin(), fixed_nodes_.end());
  fixed_nodes_.erase(std::unique(fixed_nodes_.begin(), fixed_nodes_.end()), fixed_nodes_.end());
  fixes_.push_back(std::move(s));
}

void ShellSolver::add_pressure(const PressureLoad& load) {
  pressures_.push_back(load);
  compute_forces(0.0);
}

void ShellSolver::add_nodal_force(int node, std::array<double, 3> force_N, double rise_time_s) {
  if (node < 0 || static_cast<std::size_t>(node) >= x0_.size())
    throw InputError("", 0, "nodal_force", "node index out of range");
  nodal_forces_.push_back({node, force_N, rise_time_s});
  apply_nodal_forces();
}

void ShellSolver::apply_nodal_forces() {
  const std::span<double> fext = state_.external_forces();
  for (const auto& f : nodal_forces_) {
    const double r = f.rise > 0.0 ? std::min(1.0, state_.time / f.rise) : 1.0;
    for (int k = 0; k < 3; ++k) fext[3 * f.node + k] += r * f.f[k];
  }
}

void ShellSolver::apply_constraints(double dt, double dta) {
  // The reaction is what it takes to impose the prescribed velocity.
  double* vel[6] = {state_.vx().data(), state_.vy().data(), state_.vz().data(),
                    state_.wx().data(), state_.wy().data(), state_.wz().data()};
  const std::span<double> reaction = state_.reactions();
  const double t = state_.time;
  for (int n : fixed_nodes_) reaction[3 * n] = reaction[3 * n + 1] = reaction[3 * n + 2] = 0.0;
  for (const auto& s : fixes_) {
    const double ramp = curve_mean(s.curve, t, t + dt); // v(n+1/2) acts over the step
    for (int n : s.nodes)
      for (int k = 0; k < 6; ++k) {
        if (!(s.mask & (1u << k))) continue;
        const double vp = ramp * s.value[k];
        const double mk = k < 3 ? mass_[n] : inertia_[n];
        const double r = mk * (vp - vel[k][n]) / dta;
        vel[k][n] = vp;
        if (k < 3) reaction[3 * n + k] += r;
        state_.acc.external_work += r * vp * dt;
      }
  }
}

void ShellSolver::add_nodal_force_work(double dt) {
  const double t = state_.time;
  const auto vx = state_.vx(), vy = state_.vy(), vz = state_.vz();
  for (const auto& f : nodal_forces_) { // work of the nodal forces: trapezoid in time
    const double r0 = f.rise > 0.0 ? std::min(1.0, t / f.rise) : 1.0;
    const double r1 = f.rise > 0.0 ? std::min(1.0, (t + dt) / f.rise) : 1.0;
    const int n = f.node;
    state_.acc.external_work +=
        0.5 * (r0 + r1) * dt * (f.f[0] * vx[n] + f.f[1] * vy[n] + f.f[2] * vz[n]);
  }
}

std::array<double, 3> ShellSolver::set_reaction(const std::string& name) const {
  const auto reaction = state_.reactions();
  const auto force = state_.spring_force();
  std::array<double, 3> r{0, 0, 0};
  bool found = false;
  for (const auto& s : fixes_) {
    if (s.name != name) continue;
    found = true;
    for (int n : s.nodes)
      for (int k = 0; k < 3; ++k)
        if (s.mask & (1u << k)) r[k] += reaction[3 * n + k];
  }
  for (const auto& ss : spring_sets_) {
    if (ss.name != name) continue;
    found = true;
    for (std::size_t i = ss.first; i < ss.first + ss.count; ++i) {
      const auto& s = springs_[i];
      r[0] += force[i] * s.dx, r[1] += force[i] * s.dy, r[2] += force[i] * s.dz;
    }
  }
  if (!found) throw std::invalid_argument("set_reaction: no set named " + name);
  return r;
}

std::vector<std::string> ShellSolver::reaction_set_names() const {
  std::vector<std::string> names;
  for (const auto& s : fixes_) names.push_back(s.name);
  for (const auto& s : spring_sets_) names.push_back(s.name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

} // namespace si::shell
