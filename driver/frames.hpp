#pragma once
// Results frames of both kinds of run (docs/results.md). The Euler grid's part is shared, so
// both write the same arrays.
#include "core/frame.hpp"
#include "driver/model.hpp"
#include "euler/euler_solver.hpp"

#include <memory>

namespace si::driver {

/// Cell arrays vf_<material> (per material), density (cell mass / cell volume), pressure; point
/// array velocity.
GridFrame euler_grid_frame(const euler::EulerSolver& s);

/// A rigid-plate run's frame; its time is the histories' (solver time - t_shift).
std::shared_ptr<Frame> rigid_plate_frame(const euler::EulerSolver& s, double t_shift);

/// A coupled run's frame: the shell target and the Euler grid.
std::shared_ptr<Frame> coupled_frame(const CoupledModel& m);

} // namespace si::driver
