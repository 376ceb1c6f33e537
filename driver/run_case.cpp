#include "driver/run_case.hpp"

#include "core/error.hpp"
#include "driver/euler_frame.hpp"
#include "driver/progress.hpp"
#include "driver/resources.hpp"
#include "driver/run_common.hpp"
#include "meshing/projectile.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/core.h>
#include <memory>
#include <omp.h>

namespace fs = std::filesystem;

namespace si::driver {

using euler::FaceBc;

double clear_standoff_m(const Case& c) {
  return std::max(c.projectile.standoff_m, c.euler.cell_size_m);
}

RigidPlateModel make_rigid_plate_model(const Case& c) {
  if (c.target.kind != TargetKind::rigid_plate)
    throw InputError(c.source_file, 0, "target.kind",
                     "coupled runs (plate, half_ring) are not available yet; this build runs "
                     "kind = \"rigid_plate\" (Wilbeck's rigid-plate cases)");
  const EulerConfig& e = c.euler;
  const double h = e.cell_size_m;
  if (!(h > 0) || h > 0.05)
    throw InputError(c.source_file, 0, "euler.cell_size_m", "must be in (0, 0.05] m");
  const auto [sym_x, sym_y] = mirror_planes(e.symmetry);
  if ((sym_x && c.projectile.aim_point_m[0] != 0.0) ||
      (sym_y && c.projectile.aim_point_m[1] != 0.0))
    throw InputError(c.source_file, 0, "projectile.aim_point_m",
                     "must be 0 on the symmetry plane(s); use euler.symmetry = \"none\"");
  const double R = 0.5 * c.projectile.diameter_m;
  const double lat = R + e.lateral_margin_m;
  const int nlat = static_cast<int>(std::ceil(lat / h - 1e-9));
  RigidPlateModel m;
  m.standoff_m = clear_standoff_m(c);
  m.t_shift_s = c.projectile.velocity_m_s > 0
                    ? (m.standoff_m - c.projectile.standoff_m) / c.projectile.velocity_m_s
                    : 0.0;
  const double height = m.standoff_m + c.projectile.length_m + e.front_margin_m;
  GridSpec& g = m.grid;
  g.spacing = {h, h, h};
  g.cells = {sym_x ? nlat : 2 * nlat, sym_y ? nlat : 2 * nlat,
             static_cast<int>(std::ceil(height / h - 1e-9))};
  for (int d = 0; d < 3; ++d)
    if (e.cells[d] > 0) g.cells[d] = e.cells[d];
  g.origin = {sym_x ? 0.0 : -0.5 * g.cells[0] * h, sym_y ? 0.0 : -0.5 * g.cells[1] * h, 0.0};
  if (g.num_cells() > 400'000'000ull)
    throw InputError(c.source_file, 0, "euler.cell_size_m",
                     fmt::format("gives {} cells (over 4e8): use larger cells", g.num_cells()));
  m.bc = {sym_x ? FaceBc::wall : FaceBc::outflow,
          FaceBc::outflow,
          sym_y ? FaceBc::wall : FaceBc::outflow,
          FaceBc::outflow,
          FaceBc::wall,
          FaceBc::outflow};
  m.symmetry_factor = symmetry_factor(e.symmetry);
  euler::MaterialModel gel = euler::make_material(c.projectile.resolved);
  gel.rho0_kg_m3 = c.projectile.density_kg_m3;
  m.materials = {gel, euler::void_material()};
  // Probe: the wall cells whose footprint holds the impact point (1, 2 or 4 cells).
  const double ax = c.projectile.aim_point_m[0], ay = c.projectile.aim_point_m[1];
  const double tol = 1e-9 * h;
  for (int j = 0; j < g.cells[1]; ++j)
    for (int i = 0; i < g.cells[0]; ++i) {
      const double x0 = g.origin[0] + i * h, y0 = g.origin[1] + j * h;
      if (ax >= x0 - tol && ax <= x0 + h + tol && ay >= y0 - tol && ay <= y0 + h + tol)
        m.probe_cells.push_back(g.index(i, j, 0));
    }
  if (m.probe_cells.empty())
    throw InputError(c.source_file, 0, "projectile.aim_point_m", "impact point outside the grid");
  return m;
}

std::vector<double> projectile_fractions(const Case& c, const GridSpec& g, bool use_mesh) {
  const auto& p = c.projectile;
  if (use_mesh) {
    const VolumeMesh mesh = meshing::make_projectile(p, std::max(0.5 * g.spacing[0], 0.003));
    return meshing::cell_volume_fractions(mesh, g, 4);
  }
  return euler::cylinder_fractions(g, p.aim_point_m[0], p.aim_point_m[1], 0.5 * p.diameter_m,
                                   p.standoff_m, p.standoff_m + p.length_m, 4);
}

namespace {

using Clock = std::chrono::steady_clock;

std::shared_ptr<Frame> make_frame(const euler::EulerSolver& s, double t_shift) {
  auto fr = std::make_shared<Frame>();
  fr->time = s.time() - t_shift;
  fr->cycle = s.cycle();
  fr->grid = euler_grid_frame(s);
  return fr;
}

struct Runner {
  const Case& cs;
  RunObserver& obs;
  SimulateOptions opt;
  RigidPlateModel model;
  std::unique_ptr<euler::EulerSolver> solver;
  History hist;
  std::string mass_col; ///< "mass_<gelatin material>"
  double rho0 = 0, v0 = 0, area = 0, length = 0, mass_full = 0, e0 = 0;
  double last_imp = 0, impulse = 0, t_shift = 0;
  double peak_force = 0;
  Clock::time_point start;

  Runner(const Case& c, RunObserver& o, const SimulateOptions& so) : cs(c), obs(o), opt(so) {
    model = make_rigid_plate_model(c);
    euler::SolverOptions sopt = opt.solver;
    sopt.dt_safety = c.run.dt_safety;
    sopt.dt_min_fraction = c.run.dt_min_fraction;
    solver = std::make_unique<euler::EulerSolver>(model.grid, model.materials, model.bc, sopt);
    t_shift = model.t_shift_s;
    rho0 = c.projectile.density_kg_m3;
    v0 = c.projectile.velocity_m_s;
    length = c.projectile.length_m;
    area = M_PI * 0.25 * c.projectile.diameter_m * c.projectile.diameter_m;
    Case placed = c; // the nose clear of the wall's cell layer (clear_standoff_m)
    placed.projectile.standoff_m = model.standoff_m;
    const auto frac = projectile_fractions(placed, model.grid, opt.use_mesh);
    for (std::size_t i = 0; i < frac.size(); ++i)
      if (frac[i] > 1e-12) solver->set_material(i, 0, std::min(frac[i], 1.0), rho0, 0.0);
    solver->fill_void();
    solver->set_velocity_where_mass(0, 0, -v0);
    solver->initialise();
    mass_full = solver->total_mass(0) * model.symmetry_factor;
    e0 = solver->kinetic_energy() + solver->internal_energy();
    mass_col = "mass_" + model.materials[0].name;
    record();
  }

  long long cycle() const { return solver->cycle(); }
  std::shared_ptr<Frame> frame() const { return make_frame(*solver, t_shift); }

  double energy_total() const {
    const auto& T = solver->totals();
    return solver->kinetic_energy() + solver->internal_energy() + T.hourglass_work_J +
           T.boundary_energy_J + T.remap_ke_lost_J + T.debris_energy_J;
  }

  void record() {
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
    const auto lo = s.box_lo(), hi = s.box_hi();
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
                         {"active_cells", "1",
                          static_cast<double>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])},
                         {"momentum_z_gelatin", "N s", pz},
                         {"momentum_z_walls", "N s", wz},
                         {"momentum_z_outflow", "N s", oz},
                         {"momentum_z_discarded", "N s", dz},
                         {"momentum_balance_rel", "1", (pz + wz + oz + dz - mv0) / std::abs(mv0)},
                     });
  }

  template <class OnFrame>
  RunResult loop(OnFrame&& on_frame) {
    RunResult r;
    // The clock of the histories starts with the nose at the case's standoff (t_shift).
    const double t_end = (opt.end_time_s >= 0 ? opt.end_time_s : cs.run.end_time_s) + t_shift;
    const double out_dt = cs.run.output_interval_s > 0 ? cs.run.output_interval_s : t_end;
    double next_out = 0;
    start = Clock::now();
    auto emit = [&] {
      on_frame();
      next_out += out_dt;
    };
    emit();
    ProgressThrottle progress(start);
    const double cells = static_cast<double>(model.grid.num_cells());
    while (solver->time() < t_end * (1 - 1e-12)) {
      if (obs.cancel_requested()) {
        r.cancelled = true;
        break;
      }
      if (cs.run.max_cycles > 0 && solver->cycle() >= cs.run.max_cycles) break;
      solver->step(std::min(t_end, next_out) - solver->time());
      record();
      if (solver->time() >= next_out * (1 - 1e-12)) emit();
      progress.maybe_report(obs, solver->time() - t_shift, t_end - t_shift, solver->cycle(),
                            solver->last_dt());
    }
    r.completed = !r.cancelled && solver->time() >= t_end * (1 - 1e-12);
    r.cycles = solver->cycle();
    r.end_time_s = solver->time() - t_shift;
    r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    r.cell_cycles_per_s = r.wall_s > 0 ? cells * r.cycles / r.wall_s : 0;
    return r;
  }

  void fill_summary(RunResult& r, const std::string& status) {
    Summary& S = r.summary;
    const RigidPlateMetrics mt = rigid_plate_metrics(hist);
    const auto& g = model.grid;
    S.set("case", cs.name);
    S.set("status", status);
    S.set("target", std::string("rigid_plate"));
    S.set("penetrated", false);
    S.set("time.end_s", solver->time() - t_shift);
    S.set("time.shift_s", t_shift);
    set_run_stats(S, r, static_cast<long long>(solver->cycle()), g);
    S.set("grid.symmetry_factor", model.symmetry_factor);
    S.set("grid.bytes_per_cell",
          static_cast<double>(solver->memory_bytes()) / static_cast<double>(g.num_cells()));
    S.set("projectile.mass_kg", mass_full);
    S.set("projectile.velocity_m_s", v0);
    S.set("peak.P_N", mt.peak_P_N);
    S.set("peak.t_N", mt.peak_t_N);
    S.set("peak.pressure_Pa", mt.peak_P_N * 0.5 * rho0 * v0 * v0);
    S.set("plateau.P_N", mt.plateau_P_N);
    S.set("force.peak_N", peak_force);
    S.set("impulse.N_s", impulse);
    S.set("impulse.ratio_to_mV0", mt.impulse_ratio);
    S.set("load_end_t_N", mt.load_end_t_N);
    S.set("energy.error_rel", mt.energy_error_rel);
    S.set("energy.hourglass_J", solver->totals().hourglass_work_J * model.symmetry_factor);
    S.set("energy.initial_J", e0 * model.symmetry_factor);
    {
      const auto& T = solver->totals();
      const double sf = model.symmetry_factor, mv0 = mass_full * v0;
      // Where the initial z-momentum went, as fractions of m V0 (positive = towards the plate).
      S.set("momentum.walls_ratio", -T.wall_impulse_N_s[2] * sf / mv0);
      S.set("momentum.gelatin_ratio", -solver->momentum()[2] * sf / mv0);
      S.set("momentum.outflow_ratio", -T.outflow_momentum_N_s[2] * sf / mv0);
      S.set("momentum.discarded_ratio", -T.discarded_momentum_N_s[2] * sf / mv0);
      if (const auto* b = hist.find("momentum_balance_rel"); b && !b->values.empty())
        S.set("momentum.balance_rel", b->values.back());
    }
    const auto& Tm = solver->totals();
    const double m_now = solver->total_mass(0) + Tm.outflow_mass_kg[0] + Tm.debris_mass_kg[0];
    S.set("mass.error_rel", std::abs(m_now * model.symmetry_factor - mass_full) / mass_full);
  }
};

} // namespace

RigidPlateMetrics rigid_plate_metrics(const History& h) {
  RigidPlateMetrics m;
  const auto* tn = h.find("t_N");
  const auto* pn = h.find("P_N");
  const auto* fn = h.find("F_N");
  const auto* imp = h.find("impulse");
  const auto* ee = h.find("energy_error_rel");
  if (!tn || !pn || h.rows() == 0) return m;
  double sum = 0, w = 0;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    const double t = tn->values[i], p = pn->values[i];
    if (p > m.peak_P_N) m.peak_P_N = p, m.peak_t_N = t;
    if (i > 0 && t >= 0.25 && t <= 0.75) {
      const double dt = t - tn->values[i - 1];
      sum += p * dt;
      w += dt;
    }
    if (fn && fn->values[i] > 0.2) m.load_end_t_N = t;
  }
  m.plateau_P_N = w > 0 ? sum / w : 0;
  if (imp) {
    // impulse / (m V0) = nondimensional impulse / 2 with F_N = F / (0.5 rho V^2 A) integrated
    // over t_N (the m V0 of the theory: m = rho0 A l).
    double i_n = 0;
    for (std::size_t i = 1; i < h.rows(); ++i)
      i_n += fn->values[i] * (tn->values[i] - tn->values[i - 1]);
    m.impulse_ratio = 0.5 * i_n;
  }
  if (ee) m.energy_error_rel = ee->values.back();
  return m;
}

RunResult simulate(const Case& c, RunObserver& obs, const SimulateOptions& opt) {
  const int threads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
  Runner run(c, obs, opt);
  omp_set_num_threads(threads);
  RunResult r = run.loop([&] {
    if (opt.keep_frames) obs.on_frame(run.frame());
  });
  run.fill_summary(r, run_status(r));
  r.history = std::move(run.hist);
  return r;
}

RunResult run_case(const Case& c, const fs::path& out_dir, RunObserver& obs) {
  if (c.run.threads > 0) omp_set_num_threads(c.run.threads);
  // Every check that can reject the case runs before the folder is made: bad input writes
  // nothing (the estimate first, then the model's own checks while it is built).
  check_resources(c, out_dir);
  SimulateOptions opt;
  const int threads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
  Runner run(c, obs, opt);
  omp_set_num_threads(threads); // Gmsh (meshing) may have changed the OpenMP thread count
  prepare_run_dir(c, out_dir);
  if (!c.euler.cells[0] && c.projectile.resolved.viscosity_Pa_s != 0.0)
    obs.on_log(LogLevel::warning, "gelatin viscosity is not modelled by the Euler solver yet");
  return run_with_outputs(run, c, out_dir, obs, true);
}

} // namespace si::driver
