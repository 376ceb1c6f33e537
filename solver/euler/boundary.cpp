// Domain faces: the velocity constraint of walls and symmetry planes, the wall impulse, and the
// outflow tallies of the remap. All walk the active part of a face through BrickSet::on_face.
#include "euler/euler_solver.hpp"

namespace si::euler {
template <class Fn>
void EulerSolver::for_each_face_node(int f, bool all, Fn&& fn) const {
  // The one walk over a domain face's nodes: t2 outer, t1 inner (BrickSet::on_face), so every
  // tally sums in one fixed order; nodes outside the active bricks are at rest and add nothing.
  const int d = f / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
  const int a = (f % 2 == 0) ? 0 : grid_.cells[d];
  const auto at = [&](int t1, int t2) {
    int ijk[3];
    ijk[d] = a, ijk[d1] = t1, ijk[d2] = t2;
    fn(node_index(ijk[0], ijk[1], ijk[2]));
  };
  if (!all) return act_.on_face(f, Along::node, at);
  for (int t2 = 0; t2 <= grid_.cells[d2]; ++t2)
    for (int t1 = 0; t1 <= grid_.cells[d1]; ++t1) at(t1, t2);
}

void EulerSolver::apply_velocity_bc(bool tally) {
  // Zero normal velocity on walls and symmetry planes. With `tally`, the momentum removed is
  // the impulse the wall takes and its kinetic energy leaves through the boundary.
  const auto nmass = st_.node_mass();
  for (int f = 0; f < 6; ++f) {
    if (bc_[f] != FaceBc::wall) continue;
    const auto un = st_.velocity(f / 2);
    double imp = 0, ke = 0;
    // At set-up (no tally) every node of the face: velocities may have been set anywhere.
    for_each_face_node(f, !tally, [&](std::size_t nd) {
      if (un[nd] == 0.0) return;
      imp += nmass[nd] * un[nd];
      ke += 0.5 * nmass[nd] * un[nd] * un[nd];
      un[nd] = 0.0;
    });
    // At set-up (no tally) the removed momentum is counted as discarded by initialise().
    if (tally) {
      totals_.wall_impulse_N_s[f / 2] += imp;
      totals_.face_impulse_z_N_s[f] += imp;
      totals_.boundary_energy_J += ke;
    }
  }
}

void EulerSolver::stop_at_walls() {
  // Walls and symmetry planes: zero normal velocity of unew on the active part of the faces.
  for (int f = 0; f < 6; ++f) {
    if (bc_[f] != FaceBc::wall) continue;
    auto& un = unew_[f / 2];
    for_each_face_node(f, false, [&](std::size_t nd) { un[nd] = 0.0; });
  }
}

void EulerSolver::add_wall_impulse(double dt) {
  // The wall reaction is the constraint impulse: the momentum the fluid would have gained
  // through the wall (zero where no active brick touches the wall).
  for (int f = 0; f < 6; ++f) {
    if (bc_[f] != FaceBc::wall) continue;
    const int d = f / 2;
    double imp = 0;
    for_each_face_node(f, false, [&, u = st_.velocity(d), m = st_.node_mass()](std::size_t nd) {
      imp += dt * f_[d][nd] + m[nd] * u[nd];
    });
    totals_.wall_impulse_N_s[d] += imp;
    totals_.face_impulse_z_N_s[f] += imp;
  }
}

void EulerSolver::tally_outflow_materials(int d, const std::array<std::size_t, 3>& fs) {
  // Mass and internal energy through the outflow faces normal to d (fluxes fm_, fe_ of the
  // sweep, face index i + fs[1] j + fs[2] k).
  for (int side = 0; side < 2; ++side) {
    const int f = 2 * d + side;
    if (bc_[f] != FaceBc::outflow) continue;
    const double s = side == 0 ? -1.0 : 1.0; // outward sign
    const int d1 = (d + 1) % 3, d2 = (d + 2) % 3, a = side == 0 ? 0 : grid_.cells[d];
    act_.on_face(f, Along::cell, [&](int t1, int t2) {
      int ijk[3];
      ijk[d] = a, ijk[d1] = t1, ijk[d2] = t2;
      const std::size_t fi = static_cast<std::size_t>(ijk[0]) + fs[1] * ijk[1] + fs[2] * ijk[2];
      for (int m = 0; m < nm_; ++m) {
        totals_.outflow_mass_kg[m] += s * fm_[m][fi];
        totals_.boundary_energy_J += s * fe_[m][fi];
      }
    });
  }
}

void EulerSolver::tally_outflow_momentum(int d, const std::array<std::size_t, 3>& ps) {
  // Momentum and kinetic energy through the outflow faces normal to d (node-CV fluxes psi_ of the
  // sweep; its faces on the domain face are p = 0 and p = n[d] + 1).
  const auto &gx = psi_[1], &gy = psi_[2], &gz = psi_[3], &gk = psi_[4];
  for (int side = 0; side < 2; ++side) {
    const int f = 2 * d + side;
    if (bc_[f] != FaceBc::outflow) continue;
    const int p = side == 0 ? 0 : grid_.cells[d] + 1;
    const double s = side == 0 ? -1.0 : 1.0;
    const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    act_.on_face(f, Along::node, [&](int t1, int t2) {
      int pijk[3];
      pijk[d] = p, pijk[d1] = t1, pijk[d2] = t2;
      const std::size_t pidx =
          static_cast<std::size_t>(pijk[0]) + ps[1] * pijk[1] + ps[2] * pijk[2];
      totals_.outflow_momentum_N_s[0] += s * gx[pidx];
      totals_.outflow_momentum_N_s[1] += s * gy[pidx];
      totals_.outflow_momentum_N_s[2] += s * gz[pidx];
      totals_.boundary_energy_J += s * gk[pidx];
    });
  }
}

} // namespace si::euler
