// EulerState: the block's layout (per-material cell arrays, cell-pass results, nodal velocities
// and masses, face fluxes, in that order) and the views into it.
#include "euler/euler_state.hpp"

#include <utility>

namespace si::euler {

EulerState::EulerState(int materials, std::size_t cells, std::size_t nodes,
                       std::array<std::size_t, 3> faces)
    : nm_(materials), nc_(cells), nn_(nodes), nf_(faces) {
  const std::size_t n =
      (4 * static_cast<std::size_t>(nm_) + 28) * nc_ + 4 * nn_ + nf_[0] + nf_[1] + nf_[2];
  block_.assign(n, 0.0);
  bind();
}

EulerState::EulerState(const EulerState& o)
    : nm_(o.nm_), nc_(o.nc_), nn_(o.nn_), nf_(o.nf_), block_(o.block_) {
  bind();
}

EulerState::EulerState(EulerState&& o) noexcept
    : nm_(o.nm_), nc_(o.nc_), nn_(o.nn_), nf_(o.nf_), block_(std::move(o.block_)) {
  bind();
  o = EulerState();
}

EulerState& EulerState::operator=(const EulerState& o) {
  if (this != &o) {
    nm_ = o.nm_, nc_ = o.nc_, nn_ = o.nn_, nf_ = o.nf_;
    block_ = o.block_;
    bind();
  }
  return *this;
}

EulerState& EulerState::operator=(EulerState&& o) noexcept {
  if (this != &o) {
    nm_ = o.nm_, nc_ = o.nc_, nn_ = o.nn_, nf_ = o.nf_;
    block_ = std::move(o.block_);
    bind();
    o.nm_ = 0, o.nc_ = o.nn_ = 0, o.nf_ = {0, 0, 0};
    o.block_.clear();
    o.bind();
  }
  return *this;
}

void EulerState::bind() {
  double* at = block_.data();
  auto take = [&at](std::size_t n) {
    const std::span<double> s(at, n);
    at += n;
    return s;
  };
  for (auto* table : {&vol_, &mass_, &ener_, &pm_}) {
    table->clear();
    for (int m = 0; m < nm_; ++m) table->push_back(take(nc_));
  }
  p_ = take(nc_), q_ = take(nc_), rho_ = take(nc_), c_ = take(nc_);
  hg_ = take(24 * nc_);
  for (auto& u : u_) u = take(nn_);
  nmass_ = take(nn_);
  for (int d = 0; d < 3; ++d) dvf_[d] = take(nf_[d]);
}

} // namespace si::euler
