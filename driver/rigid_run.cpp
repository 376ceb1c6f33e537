// The rigid-plate run (Wilbeck's tests): the Euler gelatin onto a wall at z = 0, advanced by the
// one time loop (loop.hpp), with the centre pressure, wall force and balances as histories.
#include "core/error.hpp"
#include "driver/frames.hpp"
#include "driver/run.hpp"
#include "driver/run_common.hpp"
#include "euler/euler_archive.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <memory>
#include <omp.h>

namespace fs = std::filesystem;

namespace si::driver {

namespace {

class RigidPlateRun final : public Run {
public:
  RigidPlateRun(const Case& c, const SimulateOptions& so) : cs(c), opt(so) {
    model = make_rigid_plate_model(c);
    solver = std::make_unique<euler::EulerSolver>(model.grid, model.materials, model.bc,
                                                  euler_options(c, opt.solver));
    t_shift = model.t_shift_s;
    rho0 = c.projectile.density_kg_m3;
    v0 = c.projectile.velocity_m_s;
    length = c.projectile.length_m;
    area = M_PI * 0.25 * c.projectile.diameter_m * c.projectile.diameter_m;
    Case placed = c; // the nose clear of the wall's cell layer (clear_standoff_m)
    placed.projectile.standoff_m = model.standoff_m;
    place_projectile(*solver, placed, model.grid, opt.use_mesh);
    mass_full = solver->total_mass(0) * model.symmetry_factor;
    e0 = solver->kinetic_energy() + solver->internal_energy();
    mass_col = "mass_" + model.materials[0].name;
    record();
  }

  // Stepper: the Euler solver, clipped onto the output and end times.
  double time() const override { return solver->time(); }
  long long cycle() const override { return solver->cycle(); }
  double last_dt() const override { return solver->last_dt(); }
  double next_dt() const override { return solver->next_dt(); }
  void step(double dt_limit) override { solver->step(dt_limit); }
  void save() override { solver->save_state(snapshot); }
  void restore() override { solver->restore_state(snapshot); }
  std::string check() override {
    const double e = solver->kinetic_energy() + solver->internal_energy();
    return std::isfinite(e) ? std::string() : "the Euler energies are not finite (NaN)";
  }

  void write_state(io::CheckpointWriter& w) override { visit_state(w); }
  void read_state(io::CheckpointReader& r) override { visit_state(r); }

  LoopPlan plan() const override {
    LoopPlan p;
    // The clock of the histories starts with the nose at the case's standoff (t_shift).
    p.t_end_s = (opt.end_time_s >= 0 ? opt.end_time_s : cs.run.end_time_s) + t_shift;
    p.out_dt_s = cs.run.output_interval_s;
    p.max_cycles = cs.run.max_cycles;
    p.t_shift_s = t_shift;
    return p;
  }
  std::shared_ptr<Frame> frame() const override { return rigid_plate_frame(*solver, t_shift); }
  double history_time() const override { return solver->time() - t_shift; }
  double grid_cells() const override { return static_cast<double>(model.grid.num_cells()); }

  double energy_total() const {
    const auto& T = solver->totals();
    return solver->kinetic_energy() + solver->internal_energy() + T.hourglass_work_J +
           T.boundary_energy_J + T.remap_ke_lost_J + T.debris_energy_J;
  }

  void record() override {
    const auto& s = *solver;
    const auto& T = s.totals();
    double p = 0;
    for (std::size_t c : model.probe_cells) p += s.pressure()[c] + s.viscosity()[c];
    p /= static_cast<double>(model.probe_cells.size());
    const double sf = model.symmetry_factor;
    // z-momentum the plate took (negative: downwards); the force on it is positive down.
    const double imp = -T.face_impulse_z_N_s[euler::zmin] * sf;
    const double force = s.last_dt() > 0 ? (imp - last_imp) / s.last_dt() : 0.0;
    last_imp = imp;
    impulse = imp;
    peak_force = std::max(peak_force, force);
    const double q = 0.5 * rho0 * v0 * v0;
    const double et = energy_total();
    const double t = s.time() - t_shift;
    const double pz = s.momentum()[2] * sf, wz = T.wall_impulse_N_s[2] * sf,
                 oz = T.outflow_momentum_N_s[2] * sf, dz = T.discarded_momentum_N_s[2] * sf;
    const double mv0 = -mass_full * v0;
    // One history row, names and units beside the values (the first row makes the columns).
    // The z-momentum balance (full-model equivalents; negative = towards the plate):
    // m V0 = gelatin + wall impulse + outflow + discarded; the last column is its relative error.
    append_row(hist, {
                         {"time", "s", t},
                         {"t_N", "1", t * v0 / length},
                         {"cycle", "1", static_cast<double>(s.cycle())},
                         {"dt", "s", s.last_dt()},
                         {"p_center", "Pa", p},
                         {"P_N", "1", p / q},
                         {"wall_force", "N", force},
                         {"F_N", "1", force / (q * area)},
                         {"impulse", "N s", imp},
                         {"energy_kinetic", "J", s.kinetic_energy() * sf},
                         {"energy_internal", "J", s.internal_energy() * sf},
                         {"energy_viscous", "J", T.viscous_work_J * sf},
                         {"energy_hourglass", "J", T.hourglass_work_J * sf},
                         {"energy_remap_ke", "J", T.remap_ke_J * sf},
                         {"energy_boundary", "J", T.boundary_energy_J * sf},
                         {"energy_total", "J", et * sf},
                         {"energy_error_rel", "1", (et - e0) / e0},
                         {mass_col.c_str(), "kg", s.total_mass(0) * sf},
                         {"mass_outflow", "kg", T.outflow_mass_kg[0] * sf},
                         {"active_cells", "1", static_cast<double>(s.active_cells())},
                         {"momentum_z_gelatin", "N s", pz},
                         {"momentum_z_walls", "N s", wz},
                         {"momentum_z_outflow", "N s", oz},
                         {"momentum_z_discarded", "N s", dz},
                         {"momentum_balance_rel", "1", (pz + wz + oz + dz - mv0) / std::abs(mv0)},
                     });
  }

  void fill_summary(RunResult& r, const std::string& status) override {
    RunSummary& S = r.summary;
    const RigidPlateMetrics mt = rigid_plate_metrics(hist);
    const auto& g = model.grid;
    S.case_name = cs.name;
    S.status = status;
    S.target = std::string("rigid_plate");
    S.penetrated = false;
    S.time_end_s = solver->time() - t_shift;
    S.time_shift_s = t_shift;
    set_run_stats(S, r, static_cast<long long>(solver->cycle()), g);
    S.grid_symmetry_factor = model.symmetry_factor;
    S.grid_bytes_per_cell =
        static_cast<double>(solver->memory_bytes()) / static_cast<double>(g.num_cells());
    S.projectile_mass_kg = mass_full;
    S.projectile_velocity_m_s = v0;
    S.peak_P_N = mt.peak_P_N;
    S.peak_t_N = mt.peak_t_N;
    S.peak_pressure_Pa = mt.peak_P_N * 0.5 * rho0 * v0 * v0;
    S.plateau_P_N = mt.plateau_P_N;
    S.force_peak_N = peak_force;
    S.impulse_N_s = impulse;
    S.impulse_ratio_to_mV0 = mt.impulse_ratio;
    S.load_end_t_N = mt.load_end_t_N;
    S.energy_error_rel = mt.energy_error_rel;
    S.energy_hourglass_J = solver->totals().hourglass_work_J * model.symmetry_factor;
    S.energy_initial_J = e0 * model.symmetry_factor;
    {
      const auto& T = solver->totals();
      const double sf = model.symmetry_factor, mv0 = mass_full * v0;
      // Where the initial z-momentum went, as fractions of m V0 (positive = towards the plate).
      S.momentum_walls_ratio = -T.wall_impulse_N_s[2] * sf / mv0;
      S.momentum_gelatin_ratio = -solver->momentum()[2] * sf / mv0;
      S.momentum_outflow_ratio = -T.outflow_momentum_N_s[2] * sf / mv0;
      S.momentum_discarded_ratio = -T.discarded_momentum_N_s[2] * sf / mv0;
      if (const auto* b = hist.find("momentum_balance_rel"); b && !b->values.empty())
        S.momentum_balance_rel = b->values.back();
    }
    const auto& Tm = solver->totals();
    const double m_now = solver->total_mass(0) + Tm.outflow_mass_kg[0] + Tm.debris_mass_kg[0];
    S.mass_error_rel = std::abs(m_now * model.symmetry_factor - mass_full) / mass_full;
  }

private:
  /// The solver (its own snapshot, not the loop's: a retry may still need that) and the
  /// accumulators of the histories.
  template <class Ar>
  void visit_state(Ar& ar) {
    euler::EulerSnapshot snap;
    if constexpr (!Ar::loading) solver->save_state(snap);
    euler::visit_fields(ar, snap);
    if constexpr (Ar::loading) solver->restore_state(snap);
    ar("rigid.last_impulse_N_s", last_imp);
    ar("rigid.impulse_N_s", impulse);
    ar("rigid.peak_force_N", peak_force);
  }

  const Case& cs;
  SimulateOptions opt;
  RigidPlateModel model;
  std::unique_ptr<euler::EulerSolver> solver;
  euler::EulerSnapshot snapshot; ///< the loop's last (a refused cycle goes back to it)
  std::string mass_col;          ///< "mass_<gelatin material>"
  double rho0 = 0, v0 = 0, area = 0, length = 0, mass_full = 0, e0 = 0;
  double last_imp = 0, impulse = 0, t_shift = 0;
  double peak_force = 0;
};

} // namespace

RunResult simulate(const Case& c, RunObserver& obs, const SimulateOptions& opt) {
  const int threads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
  RigidPlateRun run(c, opt);
  omp_set_num_threads(threads);
  RunResult r = run_loop(run, obs, [&] {
    if (opt.keep_frames) obs.on_frame(run.frame());
  });
  run.fill_summary(r, run_status(r));
  r.history = std::move(run.hist);
  return r;
}

std::unique_ptr<Run> make_rigid_plate_run(const Case& c) {
  return std::make_unique<RigidPlateRun>(c, SimulateOptions{});
}

RunResult run_case(const Case& c, const fs::path& out_dir, RunObserver& obs) {
  auto run = prepare_run(c, out_dir, [&] { return make_rigid_plate_run(c); });
  prepare_run_dir(c, out_dir);
  if (!c.euler.cells[0] && c.projectile.resolved.viscosity_Pa_s != 0.0)
    obs.on_log(LogLevel::warning, "gelatin viscosity is not modelled by the Euler solver yet");
  return run_with_outputs(*run, c, out_dir, obs, true);
}

} // namespace si::driver
