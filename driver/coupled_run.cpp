// The coupled run (plate, half-ring): the shell target (Fabric58, fixed edges or edge springs)
// and the Euler gelatin, advanced by si::coupling::CoupledStepper under the one time loop
// (loop.hpp), with whole-target histories, the momentum end rule and the penetration verdict
// (docs/coupling.md, docs/threshold.md).
#include "core/error.hpp"
#include "driver/cracks.hpp"
#include "driver/frames.hpp"
#include "driver/run.hpp"
#include "driver/run_common.hpp"
#include "euler/euler_archive.hpp"
#include "io/case/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <memory>
#include <omp.h>

namespace fs = std::filesystem;

namespace si::driver {

namespace {

class CoupledRun final : public Run {
public:
  CoupledRun(const Case& c, RunObserver& obs, const CoupledRunOptions& so)
      : cs(c), opt(so), m(make_coupled_model(c, so, obs)), sf(m.sf) {
    mass0 = m.euler->total_mass(0);
    e0 = m.euler->kinetic_energy() + m.euler->internal_energy();
    record();
  }

  coupling::CoupledStepper& stepper() { return *m.stepper; }
  const coupling::CoupledStepper& stepper() const { return *m.stepper; }

  // Stepper: the coupled pair. Its shell step is set by the last cycle, so outputs fall on the
  // next cycle (clips() false) and a limit shortens it only when it is below that step.
  double time() const override { return stepper().time(); }
  long long cycle() const override { return stepper().cycle(); }
  double last_dt() const override { return stepper().last_dt(); }
  double next_dt() const override { return stepper().next_dt(); }
  void step(double dt_limit) override {
    sums_.valid = false;
    stepper().step(dt_limit);
  }
  bool clips() const override { return false; }
  void save() override {
    stepper().save_state(snapshot);
    m.euler->save_state(euler_snapshot);
  }
  void restore() override {
    sums_.valid = false;
    stepper().restore_state(snapshot);
    m.euler->restore_state(euler_snapshot);
  }
  std::string check() override {
    const Sums& q = sums();
    const double e = q.euler_kinetic + q.euler_internal + q.shell.total();
    return std::isfinite(e) ? std::string() : "the energies are not finite (NaN)";
  }
  /// The energy sums of the current state: check() and record() both need them, and the Euler
  /// ones are serial walks over the active grid, so they are taken once a cycle (every change
  /// of the state, step, restore or read, drops them).
  struct Sums {
    bool valid = false;
    double euler_kinetic = 0, euler_internal = 0;
    shell::Energies shell;
  };
  const Sums& sums() {
    if (!sums_.valid) {
      sums_.euler_kinetic = m.euler->kinetic_energy();
      sums_.euler_internal = m.euler->internal_energy();
      sums_.shell = m.shell->energies();
      sums_.valid = true;
    }
    return sums_;
  }
  Sums sums_;

  void write_state(io::CheckpointWriter& w) override { visit_state(w); }
  void read_state(io::CheckpointReader& r) override {
    sums_.valid = false;
    visit_state(r);
  }

  LoopPlan plan() const override {
    LoopPlan p;
    p.t_end_s = end_time();
    p.out_dt_s = cs.run.output_interval_s;
    p.max_cycles = cs.run.max_cycles;
    return p;
  }
  std::shared_ptr<Frame> frame() const override { return coupled_frame(m); }
  bool end_now() override {
    delivered = momentum_delivered();
    return delivered;
  }
  double grid_cells() const override { return static_cast<double>(m.grid.num_cells()); }

  /// Mass-averaged speed along the impact direction (-z) of the gelatin beyond the back face
  /// that went through (mass_through); 0 when none.
  double residual_velocity() const {
    return mass_through > 0 ? (p_through + out_beyond_p) / mass_through : 0.0;
  }

  void record() override {
    const auto& e = *m.euler;
    const auto& T = e.totals();
    const Sums& q = sums();
    const shell::Energies& en = q.shell;
    const auto cf = whole_target(m, stepper().contact_force());
    const double f = std::sqrt(cf[0] * cf[0] + cf[1] * cf[1] + cf[2] * cf[2]);
    const double dt = stepper().last_dt();
    impulse += f * dt;
    // Multi-rate: the cycle's force is the mean of its shell sub-steps'; the largest sub-step
    // force carries the saw-tooth of the frozen gelatin (docs/coupling.md), so the peak is the
    // cycles', as the history shows it.
    peak_force = std::max(peak_force, f);
    if (f > 0 && t_first < 0) t_first = stepper().time() - dt;
    if (f > 0) t_last = stepper().time();
    // Gelatin that left the grid: the outflow totals do not say through which face, so this
    // cycle's outflow is split in proportion to the gelatin in the bottom cell layer versus all
    // boundary layers (an estimate; docs/coupling.md). The bottom layer is beyond the back face.
    const double out_now = T.outflow_mass_kg[0];
    if (out_now > out_prev) {
      const auto [bottom, all, pb] = boundary_layer_mass(m);
      if (all > 0) out_beyond += (out_now - out_prev) * bottom / all;
      if (bottom > 0 && all > 0) out_beyond_p += (out_now - out_prev) * bottom / all * pb / bottom;
    }
    out_prev = out_now;
    const GelatinState g = gelatin_state(m, cs.target.thickness_m);
    mass_beyond = g.beyond_kg + out_beyond;
    p_beyond = g.beyond_p;
    mass_through = g.through_kg + out_beyond;
    p_through = g.through_p;
    p_toward = g.toward_p;
    const double ecpl = stepper().coupling().totals().energy_J();
    const double eke = q.euler_kinetic, eie = q.euler_internal;
    const double etot = eke + eie + T.hourglass_work_J + T.boundary_energy_J + T.remap_ke_lost_J +
                        T.debris_energy_J + en.total() - en.external_work + ecpl;
    // The edge supports or springs (set_reaction: the symmetry planes' constraints are not in it).
    const double redge = sf * m.shell->set_reaction("edge_all")[2];
    // Closest approach to erosion and its distance from the impact point (initial position).
    const auto [em, em_r] = erosion_measure_max(*m.shell);
    // One history row: each column's name and unit beside its value (the first row makes the
    // columns).
    append_row(
        hist,
        {
            {"time", "s", stepper().time()},
            {"cycle", "1", static_cast<double>(stepper().cycle())},
            {"dt", "s", dt},
            {"contact_force", "N", f},
            {"contact_force_z", "N", -cf[2]},
            {"impulse", "N s", impulse},
            {"energy_euler_kinetic", "J", sf * eke},
            {"energy_euler_internal", "J", sf * eie},
            {"energy_euler_hourglass", "J", sf * T.hourglass_work_J},
            {"energy_euler_boundary", "J", sf * T.boundary_energy_J},
            {"energy_shell_kinetic", "J", sf * en.kinetic},
            {"energy_shell_internal", "J", sf * en.internal},
            {"energy_shell_hourglass", "J", sf * en.hourglass},
            {"energy_shell_eroded", "J", sf * en.eroded},
            {"energy_shell_spring_damping", "J", sf * (en.spring + en.damping)},
            {"energy_coupling", "J", sf * ecpl},
            {"energy_total", "J", sf * etot},
            {"energy_error_rel", "1", (etot - e0) / e0},
            {"eroded_elements", "1", sf * static_cast<double>(m.shell->eroded_count())},
            {"mass_beyond_back_face", "kg", sf * mass_beyond},
            {"mass_beyond_fraction", "1", mass_beyond / mass0},
            {"coupling_active_points", "1",
             static_cast<double>(stepper().coupling().active_points())},
            {"coupling_max_penetration", "m", stepper().coupling().max_penetration()},
            {"reaction_probe_near", "N", node_reaction(m, m.probe_near, m.probe_normal[0])},
            {"reaction_probe_far", "N", node_reaction(m, m.probe_far, m.probe_normal[1])},
            {"reaction_probe_edge_middle", "N", node_reaction(m, m.probe_mid, m.probe_normal[2])},
            {"reaction_edge_all", "N", redge},
            {"gelatin_momentum_toward_target", "N s", sf * p_toward},
            {"residual_velocity", "m/s", residual_velocity()},
            {"mass_through_fraction", "1", mass_through / mass0},
            {"mass_leaked_fraction", "1", g.leaked_kg / mass0},
            {"erosion_measure_max", "1", em},
            {"erosion_measure_max_r", "m", em_r},
        });
    leak_max = std::max(leak_max, g.leaked_kg / mass0);
  }

  /// Momentum end rule: the earliest and latest end (kEndMinTransits, kEndMaxTransits l / V0).
  bool momentum_rule() const { return cs.run.end_rule == EndRule::momentum && opt.end_time_s < 0; }
  double transit_s() const { return cs.projectile.length_m / cs.projectile.velocity_m_s; }
  double end_time() const {
    if (opt.end_time_s >= 0) return opt.end_time_s;
    return momentum_rule() ? kEndMaxTransits * transit_s() : cs.run.end_time_s;
  }
  /// True when the momentum rule ends the run now (after record()).
  bool momentum_delivered() const {
    return momentum_rule() && stepper().time() >= kEndMinTransits * transit_s() * (1 - 1e-12) &&
           p_toward < kEndMomentumFraction * mass0 * cs.projectile.velocity_m_s;
  }

  void fill_summary(RunResult& r, const std::string& status) override {
    RunSummary& S = r.summary;
    const auto eroded =
        static_cast<long long>(sf) * static_cast<long long>(m.shell->eroded_count());
    const double frac = mass_beyond / mass0, through = mass_through / mass0;
    cracks_ = crack_clusters({m.mesh.x, m.mesh.y, m.mesh.z, m.mesh.quads, m.mesh.fibre,
                              m.shell->state().eroded(), m.planes,
                              common_layer_angle(cs.target.layer_angles_deg)});
    const HoleStats holes = hole_stats(cracks_); // the verdict's holes are the crack clusters
    const bool hole = holes.largest_elements >= kMinHoleElements;
    const bool penetrated = hole && through > kPenetrationMassFraction;
    const double dur = t_last > t_first ? t_last - t_first : 0;
    const double mv0 = mass0 * cs.projectile.velocity_m_s; // the model's share; impulse is whole
    S.case_name = cs.name;
    S.status = status;
    S.target = std::string(cs.target.kind == TargetKind::plate ? "plate" : "half_ring");
    S.penetrated = penetrated;
    S.penetration_through_hole = hole;
    S.penetration_mass_beyond_fraction = frac;
    S.penetration_mass_through_kg = sf * mass_through;
    S.penetration_mass_through_fraction = through;
    S.penetration_mass_fraction_threshold = kPenetrationMassFraction;
    S.penetration_outflow_beyond_kg = sf * out_beyond;
    S.penetration_residual_velocity_m_s = residual_velocity();
    S.penetration_leaked_fraction_max = leak_max;
    S.hole_area_m2 = holes.area_m2;
    S.hole_largest_area_m2 = holes.largest_m2;
    S.hole_largest_elements = holes.largest_elements;
    S.hole_clusters = holes.clusters;
    S.hole_min_elements = kMinHoleElements;
    const double none = std::nan("");
    const CrackCluster* big = cracks_.empty() ? nullptr : &cracks_.front();
    const auto arm = [&](std::size_t k) {
      return big && k < big->arms.size() ? &big->arms[k] : nullptr;
    };
    S.cracks_clusters = 0;
    for (const CrackCluster& c : cracks_) S.cracks_clusters += c.copies;
    S.cracks_major_axis_deg = big ? big->major_axis_deg : none;
    S.cracks_length_major_m = big ? big->length_major_m : none;
    S.cracks_length_minor_m = big ? big->length_minor_m : none;
    S.cracks_arm1_deg = arm(0) ? arm(0)->angle_deg : none;
    S.cracks_arm1_length_m = arm(0) ? arm(0)->length_m : none;
    S.cracks_arm2_deg = arm(1) ? arm(1)->angle_deg : none;
    S.cracks_arm2_length_m = arm(1) ? arm(1)->length_m : none;
    S.end_rule = std::string(momentum_rule() ? "momentum" : "fixed");
    S.end_reason = status != "completed" ? status
                   : delivered           ? "momentum_delivered"
                   : momentum_rule()     ? "time_cap"
                                         : "end_time";
    S.end_transit_s = transit_s();
    S.end_momentum_toward_target_fraction = mv0 > 0 ? p_toward / mv0 : 0.0;
    S.eroded_elements = eroded;
    S.time_end_s = stepper().time();
    set_run_stats(S, r, static_cast<long long>(stepper().cycle()), m.grid);
    S.model_symmetry = std::string(io::to_string(cs.euler.symmetry));
    S.model_symmetry_factor = sf;
    S.shell_elements = static_cast<long long>(m.shell->num_elements()); // modelled
    S.coupling_points = static_cast<long long>(stepper().coupling().num_points());
    S.coupling_points_per_edge = static_cast<long long>(stepper().coupling().points_per_edge());
    S.projectile_mass_kg = sf * mass0;
    S.projectile_velocity_m_s = cs.projectile.velocity_m_s;
    S.force_peak_N = peak_force;
    S.force_mean_N = dur > 0 ? impulse / dur : 0.0;
    S.force_duration_s = dur;
    S.impulse_N_s = impulse;
    S.impulse_ratio_to_mV0 = impulse / (sf * mv0);
    const auto* ee = hist.find("energy_error_rel");
    S.energy_error_rel = ee && !ee->values.empty() ? ee->values.back() : 0.0;
    S.energy_initial_J = sf * e0;
    S.energy_coupling_J = sf * stepper().coupling().totals().energy_J();
    const auto& Tm = m.euler->totals();
    const double m_now = m.euler->total_mass(0) + Tm.outflow_mass_kg[0] + Tm.debris_mass_kg[0];
    S.mass_error_rel = std::abs(m_now - mass0) / mass0;
  }

  std::vector<std::pair<std::string, std::string>> extra_files() const override {
    return {{"cracks.csv", cracks_csv(cracks_)}};
  }

private:
  /// The solvers (their own snapshots, not the loop's: a retry may still need those) and the
  /// accumulators of the histories and the verdict.
  template <class Ar>
  void visit_state(Ar& ar) {
    coupling::CoupledSnapshot cs_snap;
    euler::EulerSnapshot es;
    if constexpr (!Ar::loading) stepper().save_state(cs_snap), m.euler->save_state(es);
    coupling::visit_fields(ar, cs_snap);
    euler::visit_fields(ar, es);
    if constexpr (Ar::loading) stepper().restore_state(cs_snap), m.euler->restore_state(es);
    for (auto [name, v] : {std::pair{"coupled.impulse_N_s", &impulse},
                           {"coupled.peak_force_N", &peak_force},
                           {"coupled.t_first_s", &t_first},
                           {"coupled.t_last_s", &t_last},
                           {"coupled.mass_beyond_kg", &mass_beyond},
                           {"coupled.leak_max", &leak_max},
                           {"coupled.mass_through_kg", &mass_through},
                           {"coupled.p_through", &p_through},
                           {"coupled.out_prev_kg", &out_prev},
                           {"coupled.out_beyond_kg", &out_beyond},
                           {"coupled.out_beyond_p", &out_beyond_p},
                           {"coupled.p_beyond", &p_beyond},
                           {"coupled.p_toward", &p_toward}})
      ar(name, *v);
    ar("coupled.delivered", delivered);
  }

  const Case& cs;
  CoupledRunOptions opt;
  CoupledModel m;
  coupling::CoupledSnapshot snapshot; ///< the loop's last: shell, coupling and stepper
  euler::EulerSnapshot euler_snapshot;
  /// The share of the whole target the model holds: histories and summary give whole-target
  /// values (forces, energies, masses, eroded counts).
  double sf = 1;
  double mass0 = 0, e0 = 0, impulse = 0, peak_force = 0, t_first = -1, t_last = -1;
  double mass_beyond = 0;
  double leak_max = 0; ///< largest leaked fraction over the run (GelatinState::leaked_kg)
  /// Gelatin gone through: beyond the back face and moving away from the target (-u_z > 0), plus
  /// the part of the outflow that left through the bottom face. Gelatin beyond that moves back
  /// up (leaked through an intact shell and carried by its rebound) does not count.
  double mass_through = 0, p_through = 0;
  double out_prev = 0, out_beyond = 0; ///< gelatin outflow so far; part of it through z-min
  double out_beyond_p = 0;             ///< -z momentum of that part (bottom layer's mean speed)
  double p_beyond = 0;                 ///< -z momentum of all gelatin beyond the back face
  double p_toward = 0;                 ///< gelatin momentum still moving toward the target
  bool delivered = false;              ///< the momentum rule ended the run
  std::vector<CrackCluster> cracks_;   ///< at the last fill_summary (cracks.csv)
};

} // namespace

std::unique_ptr<Run> make_coupled_run(const Case& c, RunObserver& obs,
                                      const CoupledRunOptions& opt) {
  return std::make_unique<CoupledRun>(c, obs, opt);
}

RunResult run_coupled_case(const Case& c, const fs::path& out_dir, RunObserver& obs,
                           const CoupledRunOptions& opt) {
  auto run = prepare_run(c, out_dir, [&] { return make_coupled_run(c, obs, opt); });
  if (opt.write_files) prepare_run_dir(c, out_dir);
  return run_with_outputs(*run, c, out_dir, obs, opt.write_files);
}

} // namespace si::driver
