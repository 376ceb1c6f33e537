#pragma once
// The Euler solver's saved state listed for a checkpoint (core/archive.hpp): every member of
// EulerSnapshot and its Totals, in a fixed order. The active bricks are not listed: restore_state
// derives them from the masses.
#include "core/archive.hpp"
#include "euler/euler_solver.hpp"

namespace si::euler {

template <class Ar, class S>
requires SnapshotOf<S, Totals>
void visit_fields(Ar& ar, S& t) {
  ar("viscous_work_J", t.viscous_work_J);
  ar("hourglass_work_J", t.hourglass_work_J);
  ar("remap_ke_J", t.remap_ke_J);
  ar("remap_ke_lost_J", t.remap_ke_lost_J);
  ar("boundary_energy_J", t.boundary_energy_J);
  ar("wall_impulse_N_s", t.wall_impulse_N_s);
  ar("face_impulse_z_N_s", t.face_impulse_z_N_s);
  ar("outflow_momentum_N_s", t.outflow_momentum_N_s);
  ar("discarded_momentum_N_s", t.discarded_momentum_N_s);
  ar("initial_momentum_N_s", t.initial_momentum_N_s);
  ar("outflow_mass_kg", t.outflow_mass_kg);
  ar("debris_mass_kg", t.debris_mass_kg);
  ar("debris_energy_J", t.debris_energy_J);
}

template <class Ar, class S>
requires SnapshotOf<S, EulerSnapshot>
void visit_fields(Ar& ar, S& s) {
  ar("euler.fields", s.fields);
  ar("euler.time", s.time);
  ar("euler.dt_next", s.dt_next);
  ar("euler.dt_last", s.dt_last);
  ar("euler.dt_initial", s.dt_initial);
  ar("euler.hg_power", s.hg_power);
  ar("euler.cycle", s.cycle);
  ar("euler.dt_cell", s.dt_cell);
  visit_fields(ar, s.totals);
  ar("euler.initialised", s.initialised);
  ar("euler.parallel", s.parallel);
}

} // namespace si::euler
