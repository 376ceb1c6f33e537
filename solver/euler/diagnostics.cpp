// EulerSolver's totals over the active box (mass, kinetic and internal energy, momentum): the
// diagnostics the drivers and the tests read. Kept apart from the cycle's phase files.
#include "euler/euler_solver.hpp"

namespace si::euler {

double EulerSolver::total_mass(int m) const {
  double s = 0;
  for (std::size_t c = 0; c < nc_; ++c) s += st_.mass(m)[c];
  return s;
}

double EulerSolver::kinetic_energy() const {
  const auto ux = st_.velocity(0), uy = st_.velocity(1), uz = st_.velocity(2);
  const auto nmass = st_.node_mass();
  double s = 0;
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const std::size_t nd = node_index(i, j, k);
        s += 0.5 * nmass[nd] * (ux[nd] * ux[nd] + uy[nd] * uy[nd] + uz[nd] * uz[nd]);
      }
  return s;
}

double EulerSolver::internal_energy() const {
  double s = 0;
  for (int k = lo_[2]; k < hi_[2]; ++k)
    for (int j = lo_[1]; j < hi_[1]; ++j)
      for (int i = lo_[0]; i < hi_[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        for (int m : massive_) s += st_.energy(m)[c];
      }
  return s;
}

std::array<double, 3> EulerSolver::momentum() const {
  const auto nmass = st_.node_mass();
  std::array<double, 3> s{0, 0, 0};
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j)
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        const std::size_t nd = node_index(i, j, k);
        for (int d = 0; d < 3; ++d) s[d] += nmass[nd] * st_.velocity(d)[nd];
      }
  return s;
}

} // namespace si::euler
