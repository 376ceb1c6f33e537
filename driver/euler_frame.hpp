#pragma once
// The Euler grid's part of a results frame, shared by the rigid-plate and the coupled runs, so
// both write the same arrays (docs/results.md).
#include "core/frame.hpp"
#include "euler/euler_solver.hpp"

namespace si::driver {

/// Cell arrays vf_<material> (per material), density (cell mass / cell volume), pressure; point
/// array velocity.
GridFrame euler_grid_frame(const euler::EulerSolver& s);

} // namespace si::driver
