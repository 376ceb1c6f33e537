#pragma once
// TEMP placeholder until the coupling's visit_fields land (core/archive.hpp).
#include "core/archive.hpp"
#include "coupling/coupling.hpp"

#include <stdexcept>

namespace si::coupling {

template <class Ar, class S>
requires SnapshotOf<S, CoupledSnapshot>
void visit_fields(Ar&, S&) {
  throw std::logic_error("coupled checkpoints: not yet");
}

} // namespace si::coupling
