// ShellSolver: the integration points' set-up (fabric state, crack band, nonlocal erosion) and the
// end of the element pass (the stable step). Kept apart from shell_solver.cpp to hold its size.
#include "core/error.hpp"
#include "shell/shell_solver.hpp"

#include <cmath>
#include <string>

namespace si::shell {

void ShellSolver::init_points(const std::vector<double>& size0) {
  const std::size_t ne = quads_.size(), np = ne * npt_;
  pstrain_.assign(3 * np, 0.0);
  pfailed_.assign(np, 0);
  if (material_.kind != MaterialKind::fabric58) return;
  fabric_state_.resize(np);
  for (std::size_t e = 0; e < ne; ++e)
    fabric58_set_element_size(fabric_model_, fabric_state_, e * npt_, npt_, size0[e]);
  const bool card_nl = material_.fabric.regularization == Fabric58Regularization::nonlocal;
  const double radius = options_.nonlocal_radius_m > 0.0
                            ? options_.nonlocal_radius_m
                            : (card_nl ? material_.fabric.nonlocal_radius_m : 0.0);
  if (!(radius > 0.0)) return;
  if (material_.fabric.regularization == Fabric58Regularization::crack_band)
    throw InputError("", 0, "target.resolved.regularization",
                     "nonlocal erosion replaces the crack band: set regularization = \"none\"");
  nonlocal_ = nonlocal_weights(quads_, x0_, y0_, z0_, radius, options_.symmetry_planes);
  fabric_state_.eps_nl.assign(np, 0.0);
  fabric_model_.nonlocal = true;
}

std::pair<double, long long> ShellSolver::erosion_measure_max() const {
  if (material_.kind != MaterialKind::fabric58) return {0.0, -1};
  const auto& m = fabric_model_.nonlocal ? fabric_state_.eps_nl : fabric_state_.eps_eff;
  double best = 0;
  long long where = -1;
  for (std::size_t e = 0; e < eroded_.size(); ++e) {
    if (eroded_[e]) continue;
    for (int k = 0; k < npt_; ++k)
      if (m[e * npt_ + k] > best) best = m[e * npt_ + k], where = static_cast<long long>(e);
  }
  return {best, where};
}

void ShellSolver::finish_forces(long long bad, double dtmin) {
  if (bad >= 0)
    throw SolverError("shell element " + std::to_string(bad) +
                      ": inverted or degenerate (area <= 0) at t = " + std::to_string(time_) +
                      " s");
  apply_nodal_forces();
  // With every element eroded nothing limits the step: keep the last one.
  if (std::isfinite(dtmin))
    dt_next_ = options_.dt_safety * dtmin;
  else if (!(dt_next_ > 0.0))
    dt_next_ = 1e-6;
}

} // namespace si::shell
