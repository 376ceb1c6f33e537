// EulerSolver: construction, the cycle (step), saving and restoring the state, errors and the
// deterministic reductions. The phases are in cell_pass.cpp, lagrange.cpp, remap.cpp,
// boundary.cpp and refresh.cpp; set-up in setup.cpp, totals in diagnostics.cpp.
#include "euler/euler_solver.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace si::euler {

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
  if (opt_.brick_edge < 1 || opt_.brick_halo < 0 ||
      (opt_.sparse && opt_.brick_edge * opt_.brick_halo < 2))
    throw std::invalid_argument("EulerSolver: the brick halo must span at least 2 cells");
  act_ = BrickSet(grid_.cells, opt_.brick_edge, opt_.brick_halo);

  st_ = EulerState(nm_, nc_, nn_, nf_);
  ph_.assign(nc_, 0.0);
  for (int d = 0; d < 3; ++d) {
    unew_[d].assign(nn_, 0.0);
    f_[d].assign(nn_, 0.0);
    fhg_[d].assign(nn_, 0.0);
  }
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
  std::size_t n = st_.memory_bytes();
  auto add = [&n](const std::vector<double>& v) { n += v.capacity() * sizeof(double); };
  for (int m = 0; m < nm_; ++m) add(fv_[m]), add(fm_[m]), add(fe_[m]);
  add(ph_), add(dke_), add(fmass_), add(plane_sum_);
  for (int d = 0; d < 3; ++d) add(unew_[d]), add(f_[d]), add(fhg_[d]);
  for (const auto& g : psi_) add(g);
  return n;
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

// ------------------------------------------------------------------------------ save, restore
void EulerSolver::save_state(EulerSnapshot& out) const {
  const auto block = st_.block();
  out.fields.assign(block.begin(), block.end());
  out.time = time_, out.dt_next = dt_next_, out.dt_last = dt_last_, out.dt_initial = dt_initial_;
  out.hg_power = hg_power_;
  out.cycle = cycle_;
  out.dt_cell = dt_cell_;
  out.totals = totals_;
  out.initialised = initialised_, out.parallel = par_;
}

void EulerSolver::restore_state(const EulerSnapshot& in) {
  const auto block = st_.block();
  if (in.fields.size() != block.size() || in.totals.outflow_mass_kg.size() != mat_.size())
    throw std::invalid_argument("EulerSolver::restore_state: snapshot of another grid");
  std::copy(in.fields.begin(), in.fields.end(), block.begin());
  time_ = in.time, dt_next_ = in.dt_next, dt_last_ = in.dt_last, dt_initial_ = in.dt_initial;
  hg_power_ = in.hg_power;
  cycle_ = in.cycle;
  dt_cell_ = in.dt_cell;
  totals_ = in.totals;
  initialised_ = in.initialised;
  // The active bricks follow from the masses; the node work arrays read past them start at
  // zero, as in a fresh solver (a failed step may have left values anywhere).
  update_active(true);
  std::fill(dke_.begin(), dke_.end(), 0.0);
  for (auto& u : unew_) std::fill(u.begin(), u.end(), 0.0);
  par_ = in.parallel;
}

} // namespace si::euler
