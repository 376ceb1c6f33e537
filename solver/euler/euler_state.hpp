#pragma once
// The evolving fields of an EulerSolver in one contiguous block: everything a cycle reads before
// it writes it (docs/euler.md). A copy of the block and the solver's scalars (EulerSnapshot) is
// enough to redo a step bitwise; the per-phase work arrays stay in the solver.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace si::euler {

class EulerState {
public:
  EulerState() = default;
  /// Zeroed fields for `materials` materials on `cells` cells and `nodes` nodes, with faces[d]
  /// faces normal to d.
  EulerState(int materials, std::size_t cells, std::size_t nodes, std::array<std::size_t, 3> faces);
  // The views point into the block: copies and moves rebind them to their own block.
  EulerState(const EulerState& o);
  EulerState(EulerState&& o) noexcept;
  EulerState& operator=(const EulerState& o);
  EulerState& operator=(EulerState&& o) noexcept;
  ~EulerState() = default;

  // ---- per material, per cell
  std::span<double> volume(int m) { return vol_[m]; }
  std::span<double> mass(int m) { return mass_[m]; }
  std::span<double> energy(int m) { return ener_[m]; } ///< internal energy (J), not specific
  std::span<double> material_pressure(int m) { return pm_[m]; } ///< of the last cell pass
  // ---- per cell, of the last cell pass (the coupling may change velocities after it, so a
  // restart needs them as they were, not recomputed)
  std::span<double> pressure() { return p_; }  ///< cell mean, sum alpha p
  std::span<double> viscosity() { return q_; } ///< artificial bulk viscosity
  std::span<double> density() { return rho_; } ///< 0 in cells without mass
  std::span<double> sound_speed() { return c_; }
  std::span<double> hourglass() { return hg_; } ///< 24 per cell: 8 corners x 3 forces
  // ---- per node
  std::span<double> velocity(int d) { return u_[d]; }
  std::span<double> node_mass() { return nmass_; }
  // ---- per face: Lagrangian volume fluxes (faces at the box edge may be read from an older box)
  std::span<double> face_flux(int d) { return dvf_[d]; }

  std::span<const double> volume(int m) const { return vol_[m]; }
  std::span<const double> mass(int m) const { return mass_[m]; }
  std::span<const double> energy(int m) const { return ener_[m]; }
  std::span<const double> material_pressure(int m) const { return pm_[m]; }
  std::span<const double> pressure() const { return p_; }
  std::span<const double> viscosity() const { return q_; }
  std::span<const double> density() const { return rho_; }
  std::span<const double> sound_speed() const { return c_; }
  std::span<const double> hourglass() const { return hg_; }
  std::span<const double> velocity(int d) const { return u_[d]; }
  std::span<const double> node_mass() const { return nmass_; }
  std::span<const double> face_flux(int d) const { return dvf_[d]; }

  /// The whole block, for saving and restoring it in one copy.
  std::span<const double> block() const { return block_; }
  std::span<double> block() { return block_; }
  std::size_t memory_bytes() const { return block_.capacity() * sizeof(double); }

private:
  void bind();

  int nm_ = 0;
  std::size_t nc_ = 0, nn_ = 0;
  std::array<std::size_t, 3> nf_{0, 0, 0};
  std::vector<double> block_;
  std::vector<std::span<double>> vol_, mass_, ener_, pm_;
  std::span<double> p_, q_, rho_, c_, hg_, nmass_;
  std::array<std::span<double>, 3> u_, dvf_;
};

} // namespace si::euler
