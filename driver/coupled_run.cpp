#include "driver/coupled_run.hpp"

#include "core/error.hpp"
#include "coupling/coupling.hpp"
#include "driver/euler_frame.hpp"
#include "driver/progress.hpp"
#include "driver/resources.hpp"
#include "driver/run_common.hpp"
#include "meshing/targets.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <memory>
#include <omp.h>

namespace fs = std::filesystem;

namespace si::driver {

namespace {

using Clock = std::chrono::steady_clock;

} // namespace

// Euler grid around the projectile and the impact region; a symmetric model keeps x >= 0 (and
// y >= 0). z = 0 (the impact point) is a node plane, so the flat plate starts on grid nodes.
GridSpec coupled_grid(const Case& c) {
  const EulerConfig& e = c.euler;
  const double h = e.cell_size_m;
  if (!(h > 0) || h > 0.05)
    throw InputError(c.source_file, 0, "euler.cell_size_m", "must be in (0, 0.05] m");
  const double R = 0.5 * c.projectile.diameter_m;
  const int nlat = static_cast<int>(std::ceil((R + e.lateral_margin_m) / h - 1e-9));
  const int nback = std::max(2, static_cast<int>(std::ceil(e.back_margin_m / h - 1e-9)));
  const double top = c.projectile.standoff_m + c.projectile.length_m + e.front_margin_m;
  const int nup = static_cast<int>(std::ceil(top / h - 1e-9));
  const auto [sx, sy] = symmetry_planes(c);
  GridSpec g;
  g.spacing = {h, h, h};
  g.cells = {sx ? nlat : 2 * nlat, sy ? nlat : 2 * nlat, nback + nup};
  for (int d = 0; d < 3; ++d)
    if (e.cells[d] > 0) g.cells[d] = e.cells[d];
  // Centred on the aim point in x, y (or starting on the symmetry planes); snapped to whole
  // cells so z = 0 stays a node plane.
  const double ax = std::round(c.projectile.aim_point_m[0] / h) * h;
  const double ay = std::round(c.projectile.aim_point_m[1] / h) * h;
  g.origin = {sx ? 0.0 : ax - 0.5 * g.cells[0] * h, sy ? 0.0 : ay - 0.5 * g.cells[1] * h,
              -nback * h};
  if (g.num_cells() > 400'000'000ull)
    throw InputError(c.source_file, 0, "euler.cell_size_m",
                     fmt::format("gives {} cells (over 4e8): use larger cells", g.num_cells()));
  return g;
}

std::array<bool, 2> symmetry_planes(const Case& c) {
  const std::array<bool, 2> planes = mirror_planes(c.euler.symmetry);
  const auto& aim = c.projectile.aim_point_m;
  if ((planes[0] && aim[0] != 0.0) || (planes[1] && aim[1] != 0.0) ||
      (planes[0] && c.target.kind == TargetKind::half_ring &&
       c.target.impact == ImpactLocation::side))
    throw InputError(c.source_file, 0, "euler.symmetry",
                     "a symmetric model needs the impact on its symmetry plane(s) (aim point 0, "
                     "centre impact); use symmetry = \"none\"");
  return planes;
}

HoleStats eroded_clusters(const shell::ShellSolver& s, std::array<bool, 2> planes) {
  const std::size_t ne = s.num_elements();
  std::vector<int> parent(ne), first(s.num_nodes(), -1);
  for (std::size_t e = 0; e < ne; ++e) parent[e] = static_cast<int>(e);
  const auto root = [&](int e) {
    while (parent[e] != e) e = parent[e] = parent[parent[e]];
    return e;
  };
  for (std::size_t e = 0; e < ne; ++e) {
    if (!s.state().eroded()[e]) continue;
    for (int n : s.quads()[e]) {
      if (first[n] < 0) {
        first[n] = static_cast<int>(e);
        continue;
      }
      const int a = root(static_cast<int>(e)), b = root(first[n]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b); // deterministic: smaller index wins
    }
  }
  // A cluster that touches a symmetry plane continues in the mirrored part: it stands for 2
  // (4 at both planes) of itself; one that does not has its copies there, counted as clusters.
  std::vector<std::uint8_t> touches(ne, 0); // bit 0: x = 0, bit 1: y = 0 (per root)
  for (std::size_t e = 0; e < ne; ++e) {
    if (!s.state().eroded()[e]) continue;
    for (int n : s.quads()[e]) {
      if (planes[0] && on_symmetry_plane(s.initial_x()[n])) touches[root(static_cast<int>(e))] |= 1;
      if (planes[1] && on_symmetry_plane(s.initial_y()[n])) touches[root(static_cast<int>(e))] |= 2;
    }
  }
  const double copies = (planes[0] ? 2.0 : 1.0) * (planes[1] ? 2.0 : 1.0);
  std::vector<double> area(ne, 0.0);
  std::vector<long long> count(ne, 0);
  HoleStats h;
  for (std::size_t e = 0; e < ne; ++e) {
    if (!s.state().eroded()[e]) continue;
    const auto& q = s.quads()[e];
    const auto x0 = s.initial_x(), y0 = s.initial_y(), z0 = s.initial_z();
    const double d1[3] = {x0[q[2]] - x0[q[0]], y0[q[2]] - y0[q[0]], z0[q[2]] - z0[q[0]]};
    const double d2[3] = {x0[q[3]] - x0[q[1]], y0[q[3]] - y0[q[1]], z0[q[3]] - z0[q[1]]};
    const double cx = d1[1] * d2[2] - d1[2] * d2[1], cy = d1[2] * d2[0] - d1[0] * d2[2],
                 cz = d1[0] * d2[1] - d1[1] * d2[0];
    const double a = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    const int r = root(static_cast<int>(e));
    const double images = ((touches[r] & 1) ? 2.0 : 1.0) * ((touches[r] & 2) ? 2.0 : 1.0);
    if (count[r] == 0) h.clusters += static_cast<long long>(copies / images);
    const long long mult = static_cast<long long>(images);
    area[r] += a * images, count[r] += mult, h.area_m2 += a * copies;
  }
  for (std::size_t e = 0; e < ne; ++e)
    if (count[e] > h.largest_elements || (count[e] == h.largest_elements && area[e] > h.largest_m2))
      h.largest_elements = count[e], h.largest_m2 = area[e];
  return h;
}

namespace {

/// Marks the elements whose initial centroid lies within `radius` (x-y) of the aim point as
/// eroded: the pre-cut hole of CoupledRunOptions (a test hook).
void precut_hole(shell::ShellSolver& s, const std::array<double, 2>& aim, double radius) {
  for (std::size_t e = 0; e < s.num_elements(); ++e) {
    double cx = 0, cy = 0;
    for (int n : s.quads()[e]) cx += 0.25 * s.initial_x()[n], cy += 0.25 * s.initial_y()[n];
    const double dx = cx - aim[0], dy = cy - aim[1];
    if (dx * dx + dy * dy <= radius * radius) s.erode_element(e);
  }
}

struct CoupledRunner {
  const Case& cs;
  RunObserver& obs;
  CoupledRunOptions opt;
  ShellMesh mesh;
  GridSpec grid;
  std::unique_ptr<euler::EulerSolver> euler;
  std::unique_ptr<shell::ShellSolver> shell;
  std::unique_ptr<coupling::CoupledStepper> stepper;
  History hist;
  int probe_near = -1, probe_far = -1, probe_mid = -1;
  /// Symmetry planes x = 0, y = 0 of the model and the share of the whole target it holds:
  /// histories and summary give whole-target values (forces, energies, masses, eroded counts).
  std::array<bool, 2> planes{false, false};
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
  const char* end_reason = "end_time";
  Clock::time_point start;

  CoupledRunner(const Case& c, RunObserver& o, const CoupledRunOptions& so)
      : cs(c), obs(o), opt(so) {
    if (c.target.kind != TargetKind::plate && c.target.kind != TargetKind::half_ring)
      throw InputError(c.source_file, 0, "target.kind",
                       "run_coupled_case runs kind = \"plate\" or \"half_ring\"");
    planes = symmetry_planes(c);
    sf = symmetry_factor(c.euler.symmetry);
    mesh = meshing::make_target(c.target, c.euler.symmetry);
    shell::ShellSection sec;
    sec.thickness_m = c.target.thickness_m;
    sec.layer_angles_deg = c.target.layer_angles_deg;
    if (sec.layer_angles_deg.empty())
      sec.layer_angles_deg.assign(std::max(1, c.target.layers), 0.0);
    shell::ShellMaterial mat;
    mat.kind = shell::MaterialKind::fabric58;
    mat.fabric = c.target.resolved;
    shell::ShellOptions sopt;
    sopt.dt_safety = c.run.dt_safety;
    sopt.symmetry_planes = planes;
    if (opt.force_parallel) sopt.parallel_min = 0;
    shell = std::make_unique<shell::ShellSolver>(mesh, sec, mat, sopt);
    for (const auto& note : shell->material_notes()) obs.on_log(LogLevel::info, note);
    const NodeSet* edge = mesh.find_set("edge_all");
    if (!edge) throw InputError(c.source_file, 0, "target", "mesh has no edge_all node set");
    if (c.target.boundary == BoundaryKind::fixed)
      shell->fix("edge_all", edge->nodes, shell::dof_all); // clamped: all DOFs
    else
      shell->add_springs("edge_all", edge->nodes, c.target.springs);
    // Mirror planes: no normal motion, no rotation about the in-plane axes (pseudo-vector).
    if (planes[0])
      shell->fix("symmetry_x", mesh.find_set("symmetry_x")->nodes,
                 shell::dof_x | shell::dof_ry | shell::dof_rz);
    if (planes[1])
      shell->fix("symmetry_y", mesh.find_set("symmetry_y")->nodes,
                 shell::dof_y | shell::dof_rx | shell::dof_rz);
    if (opt.precut_hole_radius_m > 0)
      precut_hole(*shell, c.projectile.aim_point_m, opt.precut_hole_radius_m);
    auto probe = [&](const char* name) {
      const NodeSet* s = mesh.find_set(name);
      return s && !s->nodes.empty() ? s->nodes.front() : -1;
    };
    probe_near = probe("probe_near"), probe_far = probe("probe_far");
    probe_mid = probe("probe_edge_middle");

    grid = coupled_grid(c);
    if (sf > 1)
      obs.on_log(LogLevel::info,
                 fmt::format("symmetric model ({}): {} of the target; histories and summary give "
                             "whole-target values",
                             io::to_string(c.euler.symmetry), sf == 4 ? "a quarter" : "half"));
    euler::MaterialModel gel = euler::make_material(c.projectile.resolved);
    gel.rho0_kg_m3 = c.projectile.density_kg_m3;
    std::array<euler::FaceBc, 6> bc;
    bc.fill(euler::FaceBc::outflow);
    if (planes[0]) bc[0] = euler::FaceBc::wall; // x-min face on x = 0
    if (planes[1]) bc[2] = euler::FaceBc::wall; // y-min face on y = 0
    euler::SolverOptions eopt;
    eopt.dt_safety = c.run.dt_safety;
    eopt.dt_min_fraction = c.run.dt_min_fraction;
    if (opt.force_parallel) eopt.parallel_min_cells = 1;
    euler = std::make_unique<euler::EulerSolver>(
        grid, std::vector<euler::MaterialModel>{gel, euler::void_material()}, bc, eopt);
    const auto frac = projectile_fractions(c, grid, opt.use_mesh);
    for (std::size_t i = 0; i < frac.size(); ++i)
      if (frac[i] > 1e-12)
        euler->set_material(i, 0, std::min(frac[i], 1.0), c.projectile.density_kg_m3, 0.0);
    euler->fill_void();
    euler->set_velocity_where_mass(0, 0, -c.projectile.velocity_m_s);
    euler->initialise();
    mass0 = euler->total_mass(0);
    e0 = euler->kinetic_energy() + euler->internal_energy();
    coupling::CouplingOptions copt = opt.coupling;
    copt.stiffness_factor = c.coupling.stiffness_factor; // the case's [coupling] table
    copt.vf_threshold = c.coupling.vf_threshold;
    copt.damping_ratio = c.coupling.damping_ratio;
    copt.points_per_edge = c.coupling.points_per_edge;
    stepper = std::make_unique<coupling::CoupledStepper>(*euler, *shell, copt);
    record();
  }

  /// Height of the back-face reference per grid column: the z of the element whose centroid is
  /// nearest in x, y among those whose x-y box holds the column centre (eroded ones included, so
  /// a hole still has a face); NaN where no element covers the column.
  std::vector<double> column_surface(std::vector<std::uint8_t>* intact = nullptr) const {
    const int nx = grid.cells[0], ny = grid.cells[1];
    const double h = grid.spacing[0];
    std::vector<double> zs(static_cast<std::size_t>(nx) * ny,
                           std::numeric_limits<double>::quiet_NaN());
    std::vector<double> best(zs.size(), std::numeric_limits<double>::infinity());
    if (intact) intact->assign(zs.size(), 0);
    const auto& s = *shell;
    for (std::size_t e = 0; e < s.num_elements(); ++e) {
      const auto& q = s.quads()[e];
      const auto sx = s.state().x(), sy = s.state().y(), sz = s.state().z();
      double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30, cx = 0, cy = 0, cz = 0;
      for (int n : q) {
        x0 = std::min(x0, sx[n]), x1 = std::max(x1, sx[n]);
        y0 = std::min(y0, sy[n]), y1 = std::max(y1, sy[n]);
        cx += 0.25 * sx[n], cy += 0.25 * sy[n], cz += 0.25 * sz[n];
      }
      const int i0 = std::max(0, static_cast<int>(std::ceil((x0 - grid.origin[0]) / h - 0.5)));
      const int i1 =
          std::min(nx - 1, static_cast<int>(std::floor((x1 - grid.origin[0]) / h - 0.5)));
      const int j0 = std::max(0, static_cast<int>(std::ceil((y0 - grid.origin[1]) / h - 0.5)));
      const int j1 =
          std::min(ny - 1, static_cast<int>(std::floor((y1 - grid.origin[1]) / h - 0.5)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const double px = grid.origin[0] + (i + 0.5) * h, py = grid.origin[1] + (j + 0.5) * h;
          const double d2 = (px - cx) * (px - cx) + (py - cy) * (py - cy);
          const std::size_t col_ix = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
          if (!(d2 < best[col_ix])) continue;
          best[col_ix] = d2, zs[col_ix] = cz;
          if (intact) (*intact)[col_ix] = s.state().eroded()[e] ? 0 : 1;
        }
    }
    return zs;
  }

  /// Mean z-velocity of cell (i, j, k): the average of its 8 nodes.
  double cell_uz(int i, int j, int k) const {
    const auto uz = euler->velocity(2);
    double u = 0;
    for (int c = 0; c < 8; ++c)
      u += uz[euler->node_index(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))];
    return 0.125 * u;
  }

  /// One pass over the gelatin. Beyond the back face: cells more than one cell below the local
  /// back face (column_surface() - t/2 - h); columns no element covers do not count. Returns
  /// the mass beyond, its momentum along -z, and the momentum still moving toward the target
  /// (cells not beyond: sum of m max(0, -u_z)), for the end rule.
  /// Leaked: more than two cells below the back face of an intact element. The gelatin a shell
  /// carries while it crosses cells sits in the cell it has just left (a volume fraction has no
  /// position inside its cell), up to two cells behind it and moving with it (docs/coupling.md,
  /// "Leakage"); that is not a leak.
  struct GelatinState {
    double beyond_kg = 0, beyond_p = 0, toward_p = 0;
    double through_kg = 0, through_p = 0; ///< the part beyond that moves away (-u_z > 0)
    double leaked_kg = 0;
  };
  GelatinState gelatin_state() const {
    const int nx = grid.cells[0], ny = grid.cells[1], nz = grid.cells[2];
    const double h = grid.spacing[0];
    std::vector<std::uint8_t> intact;
    const std::vector<double> zs = column_surface(&intact);
    const double off = 0.5 * cs.target.thickness_m + h;
    const auto m = euler->mass(0);
    GelatinState g;
    for (int k = 0; k < nz; ++k) {
      const double zc = grid.origin[2] + (k + 0.5) * h;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const double mc = m[grid.index(i, j, k)];
          if (mc == 0) continue;
          const std::size_t col = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
          const double z = zs[col];
          const double p = -mc * cell_uz(i, j, k);              // toward the target (-z) positive
          const bool beyond = std::isfinite(z) && zc < z - off; // NaN: no element covers it
          if (beyond) g.beyond_kg += mc, g.beyond_p += p;
          if (beyond && zc < z - off - h && intact[col]) g.leaked_kg += mc;
          if (beyond && p > 0)
            g.through_kg += mc, g.through_p += p;
          else if (p > 0)
            g.toward_p += p;
        }
    }
    return g;
  }

  /// Gelatin in the bottom cell layer and in all outflow boundary layers (a symmetry plane is a
  /// wall), and the bottom layer's -z momentum (for the split of the outflow by face).
  std::array<double, 3> boundary_layer_mass() const {
    const int nx = grid.cells[0], ny = grid.cells[1], nz = grid.cells[2];
    const auto m = euler->mass(0);
    double bottom = 0, all = 0, pb = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const bool lat = (i == 0 && !planes[0]) || (j == 0 && !planes[1]) || i == nx - 1 ||
                           j == ny - 1 || k == nz - 1;
          if (!lat && k != 0) continue;
          const double mc = m[grid.index(i, j, k)];
          all += mc;
          if (k == 0 && mc > 0) bottom += mc, pb -= mc * cell_uz(i, j, k);
        }
    return {bottom, all, pb};
  }

  /// Mass-averaged speed along the impact direction (-z) of the gelatin beyond the back face
  /// that went through (mass_through); 0 when none.
  double residual_velocity() const {
    return mass_through > 0 ? (p_through + out_beyond_p) / mass_through : 0.0;
  }

  /// The whole target's force from the model's: components across a symmetry plane cancel with
  /// the mirrored part, the others add up (sf copies).
  std::array<double, 3> whole(const std::array<double, 3>& v) const {
    return {planes[0] ? 0.0 : sf * v[0], planes[1] ? 0.0 : sf * v[1], sf * v[2]};
  }

  /// Reaction magnitude of a node of the whole target: a node on a symmetry plane is held half
  /// by the model (its mirror the other half), so the in-plane components double and the
  /// normal one cancels.
  double node_reaction(int n) const {
    if (n < 0) return 0;
    const std::size_t i = static_cast<std::size_t>(n);
    // Support and spring forces on the node (one of the two is zero on an edge node).
    std::array<double, 3> r{};
    const auto& st = shell->state();
    for (int d = 0; d < 3; ++d) r[d] = st.reactions()[3 * i + d] + st.spring_forces()[3 * i + d];
    for (int a = 0; a < 2; ++a) {
      if (!planes[a] || !on_symmetry_plane(a == 0 ? shell->initial_x()[i] : shell->initial_y()[i]))
        continue;
      for (int d = 0; d < 3; ++d) r[d] = d == a ? 0.0 : 2.0 * r[d];
    }
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  }

  void record() {
    const auto& e = *euler;
    const auto& T = e.totals();
    const auto en = shell->energies();
    const auto cf = whole(stepper->contact_force());
    const double f = std::sqrt(cf[0] * cf[0] + cf[1] * cf[1] + cf[2] * cf[2]);
    const double dt = stepper->last_dt();
    impulse += f * dt;
    peak_force = std::max(peak_force, f);
    if (f > 0 && t_first < 0) t_first = stepper->time() - dt;
    if (f > 0) t_last = stepper->time();
    // Gelatin that left the grid: the outflow totals do not say through which face, so this
    // cycle's outflow is split in proportion to the gelatin in the bottom cell layer versus all
    // boundary layers (an estimate; docs/coupling.md). The bottom layer is beyond the back face.
    const double out_now = T.outflow_mass_kg[0];
    if (out_now > out_prev) {
      const auto [bottom, all, pb] = boundary_layer_mass();
      if (all > 0) out_beyond += (out_now - out_prev) * bottom / all;
      if (bottom > 0 && all > 0) out_beyond_p += (out_now - out_prev) * bottom / all * pb / bottom;
    }
    out_prev = out_now;
    const GelatinState g = gelatin_state();
    mass_beyond = g.beyond_kg + out_beyond;
    p_beyond = g.beyond_p;
    mass_through = g.through_kg + out_beyond;
    p_through = g.through_p;
    p_toward = g.toward_p;
    const double ecpl = stepper->coupling().totals().energy_J();
    const double etot = e.kinetic_energy() + e.internal_energy() + T.hourglass_work_J +
                        T.boundary_energy_J + T.remap_ke_lost_J + T.debris_energy_J + en.total() -
                        en.external_work + ecpl;
    // The edge supports or springs (set_reaction: the symmetry planes' constraints are not in it).
    const double redge = sf * shell->set_reaction("edge_all")[2];
    // Closest approach to erosion and its distance from the impact point (initial position).
    const auto em = shell->erosion_measure_max();
    double em_r = 0;
    if (em.second >= 0) {
      double cx = 0, cy = 0, cz = 0;
      for (int n : shell->quads()[static_cast<std::size_t>(em.second)])
        cx += 0.25 * shell->initial_x()[n], cy += 0.25 * shell->initial_y()[n],
            cz += 0.25 * shell->initial_z()[n];
      em_r = std::sqrt(cx * cx + cy * cy + cz * cz);
    }
    // One history row: each column's name and unit beside its value (the first row makes the
    // columns).
    append_row(hist, {
                         {"time", "s", stepper->time()},
                         {"cycle", "1", static_cast<double>(stepper->cycle())},
                         {"dt", "s", dt},
                         {"contact_force", "N", f},
                         {"contact_force_z", "N", -cf[2]},
                         {"impulse", "N s", impulse},
                         {"energy_euler_kinetic", "J", sf * e.kinetic_energy()},
                         {"energy_euler_internal", "J", sf * e.internal_energy()},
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
                         {"eroded_elements", "1", sf * static_cast<double>(shell->eroded_count())},
                         {"mass_beyond_back_face", "kg", sf * mass_beyond},
                         {"mass_beyond_fraction", "1", mass_beyond / mass0},
                         {"coupling_active_points", "1",
                          static_cast<double>(stepper->coupling().active_points())},
                         {"coupling_max_penetration", "m", stepper->coupling().max_penetration()},
                         {"reaction_probe_near", "N", node_reaction(probe_near)},
                         {"reaction_probe_far", "N", node_reaction(probe_far)},
                         {"reaction_probe_edge_middle", "N", node_reaction(probe_mid)},
                         {"reaction_edge_all", "N", redge},
                         {"gelatin_momentum_toward_target", "N s", sf * p_toward},
                         {"residual_velocity", "m/s", residual_velocity()},
                         {"mass_through_fraction", "1", mass_through / mass0},
                         {"mass_leaked_fraction", "1", g.leaked_kg / mass0},
                         {"erosion_measure_max", "1", em.first},
                         {"erosion_measure_max_r", "m", em_r},
                     });
    leak_max = std::max(leak_max, g.leaked_kg / mass0);
  }

  long long cycle() const { return stepper->cycle(); }

  std::shared_ptr<Frame> frame() const {
    auto fr = std::make_shared<Frame>();
    fr->time = stepper->time();
    fr->cycle = stepper->cycle();
    ShellFrame sf;
    shell->fill_frame(sf);
    fr->shell = std::move(sf);
    fr->grid = euler_grid_frame(*euler);
    return fr;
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
    return momentum_rule() && stepper->time() >= kEndMinTransits * transit_s() * (1 - 1e-12) &&
           p_toward < kEndMomentumFraction * mass0 * cs.projectile.velocity_m_s;
  }

  template <class OnFrame>
  RunResult loop(OnFrame&& on_frame) {
    RunResult r;
    const double t_end = end_time();
    const double out_dt = cs.run.output_interval_s > 0 ? cs.run.output_interval_s : t_end;
    double next_out = 0;
    bool delivered = false;
    start = Clock::now();
    on_frame();
    next_out += out_dt;
    ProgressThrottle progress(start);
    while (stepper->time() < t_end * (1 - 1e-12)) {
      if (obs.cancel_requested()) {
        r.cancelled = true;
        break;
      }
      if (cs.run.max_cycles > 0 && stepper->cycle() >= cs.run.max_cycles) break;
      stepper->step(); // the shell's step cannot be clipped: outputs land on the next cycle
      record();
      delivered = momentum_delivered();
      if (delivered || stepper->time() >= next_out * (1 - 1e-12)) {
        on_frame(); // the last state is always a frame when the momentum rule ends the run
        while (next_out <= stepper->time()) next_out += out_dt;
      }
      if (delivered) break;
      progress.maybe_report(obs, stepper->time(), t_end, stepper->cycle(), stepper->last_dt());
    }
    r.completed = !r.cancelled && (delivered || stepper->time() >= t_end * (1 - 1e-12));
    if (r.completed)
      end_reason = delivered ? "momentum_delivered" : (momentum_rule() ? "time_cap" : "end_time");
    r.cycles = stepper->cycle();
    r.end_time_s = stepper->time();
    r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    r.cell_cycles_per_s =
        r.wall_s > 0 ? grid.num_cells() * static_cast<double>(r.cycles) / r.wall_s : 0;
    return r;
  }

  void fill_summary(RunResult& r, const std::string& status) {
    Summary& S = r.summary;
    const auto eroded = static_cast<long long>(sf) * static_cast<long long>(shell->eroded_count());
    const double frac = mass_beyond / mass0, through = mass_through / mass0;
    const HoleStats holes = eroded_clusters(*shell, planes);
    const bool hole = holes.largest_elements >= kMinHoleElements;
    const bool penetrated = hole && through > kPenetrationMassFraction;
    const double dur = t_last > t_first ? t_last - t_first : 0;
    const double mv0 = mass0 * cs.projectile.velocity_m_s; // the model's share; impulse is whole
    S.set("case", cs.name);
    S.set("status", status);
    S.set("target", std::string(cs.target.kind == TargetKind::plate ? "plate" : "half_ring"));
    S.set("penetrated", penetrated);
    S.set("penetration.through_hole", hole);
    S.set("penetration.mass_beyond_fraction", frac);
    S.set("penetration.mass_through_kg", sf * mass_through);
    S.set("penetration.mass_through_fraction", through);
    S.set("penetration.mass_fraction_threshold", kPenetrationMassFraction);
    S.set("penetration.outflow_beyond_kg", sf * out_beyond);
    S.set("penetration.residual_velocity_m_s", residual_velocity());
    S.set("penetration.leaked_fraction_max", leak_max);
    S.set("hole.area_m2", holes.area_m2);
    S.set("hole.largest_area_m2", holes.largest_m2);
    S.set("hole.largest_elements", holes.largest_elements);
    S.set("hole.clusters", holes.clusters);
    S.set("hole.min_elements", kMinHoleElements);
    S.set("end.rule", std::string(momentum_rule() ? "momentum" : "fixed"));
    S.set("end.reason", std::string(status == "completed" ? end_reason : status.c_str()));
    S.set("end.transit_s", transit_s());
    S.set("end.momentum_toward_target_fraction", mv0 > 0 ? p_toward / mv0 : 0.0);
    S.set("eroded_elements", eroded);
    S.set("time.end_s", stepper->time());
    set_run_stats(S, r, static_cast<long long>(stepper->cycle()), grid);
    S.set("model.symmetry", std::string(io::to_string(cs.euler.symmetry)));
    S.set("model.symmetry_factor", sf);
    S.set("shell.elements", static_cast<long long>(shell->num_elements())); // modelled
    S.set("coupling.points", static_cast<long long>(stepper->coupling().num_points()));
    S.set("coupling.points_per_edge",
          static_cast<long long>(stepper->coupling().points_per_edge()));
    S.set("projectile.mass_kg", sf * mass0);
    S.set("projectile.velocity_m_s", cs.projectile.velocity_m_s);
    S.set("force.peak_N", peak_force);
    S.set("force.mean_N", dur > 0 ? impulse / dur : 0.0);
    S.set("force.duration_s", dur);
    S.set("impulse.N_s", impulse);
    S.set("impulse.ratio_to_mV0", impulse / (sf * mv0));
    const auto* ee = hist.find("energy_error_rel");
    S.set("energy.error_rel", ee && !ee->values.empty() ? ee->values.back() : 0.0);
    S.set("energy.initial_J", sf * e0);
    S.set("energy.coupling_J", sf * stepper->coupling().totals().energy_J());
    const auto& Tm = euler->totals();
    const double m_now = euler->total_mass(0) + Tm.outflow_mass_kg[0] + Tm.debris_mass_kg[0];
    S.set("mass.error_rel", std::abs(m_now - mass0) / mass0);
  }
};

} // namespace

RunResult run_coupled_case(const Case& c, const fs::path& out_dir, RunObserver& obs,
                           const CoupledRunOptions& opt) {
  if (c.run.threads > 0) omp_set_num_threads(c.run.threads);
  // Bad input writes nothing: the estimate and the model's own checks come first.
  check_resources(c, out_dir);
  const int threads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
  CoupledRunner run(c, obs, opt);
  omp_set_num_threads(threads); // Gmsh (meshing) may have changed the OpenMP thread count
  if (opt.write_files) prepare_run_dir(c, out_dir);
  return run_with_outputs(run, c, out_dir, obs, opt.write_files);
}

} // namespace si::driver
