// EulerSolver's totals over the active bricks (mass, kinetic and internal energy, momentum): the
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
  const auto [k0, k1] = act_.planes(Along::node);
  for (int k = k0; k < k1; ++k)
    act_.rows(k, Along::node, Along::node, Along::node, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t nd = node_index(i, j, k);
        s += 0.5 * nmass[nd] * (ux[nd] * ux[nd] + uy[nd] * uy[nd] + uz[nd] * uz[nd]);
      }
    });
  return s;
}

double EulerSolver::internal_energy() const {
  double s = 0;
  const auto [k0, k1] = act_.planes(Along::cell);
  for (int k = k0; k < k1; ++k)
    act_.rows(k, Along::cell, Along::cell, Along::cell, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        for (int m : massive_) s += st_.energy(m)[c];
      }
    });
  return s;
}

std::array<double, 3> EulerSolver::momentum() const {
  const auto nmass = st_.node_mass();
  std::array<double, 3> s{0, 0, 0};
  const auto [k0, k1] = act_.planes(Along::node);
  for (int k = k0; k < k1; ++k)
    act_.rows(k, Along::node, Along::node, Along::node, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t nd = node_index(i, j, k);
        for (int d = 0; d < 3; ++d) s[d] += nmass[nd] * st_.velocity(d)[nd];
      }
    });
  return s;
}

} // namespace si::euler
