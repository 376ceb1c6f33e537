#pragma once
// Runs a case: builds the Euler grid from the case, drives the time loop, records histories and
// writes the run folder (case.toml, histories.csv, summary.json, results.pvd + frames). Used by
// `softimpact run`, `softimpact calibrate` and the desktop app (docs/time-loop.md).
#include "core/case.hpp"
#include "core/grid.hpp"
#include "core/history.hpp"
#include "core/run.hpp"
#include "euler/euler_solver.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace si::driver {

struct RunResult {
  std::filesystem::path out_dir;
  bool completed = false; ///< reached the end time
  bool cancelled = false;
  long long cycles = 0;
  double end_time_s = 0;
  double wall_s = 0;
  double cell_cycles_per_s = 0; ///< active + inactive grid cells x cycles / wall second
  History history;
  Summary summary;
};

/// The mirror planes (x = 0, y = 0) of a symmetric model: half keeps x >= 0, quarter x, y >= 0.
inline std::array<bool, 2> mirror_planes(Symmetry s) {
  return {s != Symmetry::none, s == Symmetry::quarter};
}
/// The copies of the model that make the whole target: 2 per mirror plane (1, 2 or 4).
inline double symmetry_factor(Symmetry s) {
  const auto p = mirror_planes(s);
  return (p[0] ? 2.0 : 1.0) * (p[1] ? 2.0 : 1.0);
}

/// The Euler model of a rigid-plate case: grid (wall at z = 0), materials, boundaries, the
/// probe cells (wall cells under the impact point) and the symmetry factor (4 quarter, 2 half).
struct RigidPlateModel {
  GridSpec grid;
  std::vector<euler::MaterialModel> materials; ///< gelatin, void
  std::array<euler::FaceBc, 6> bc{};
  std::vector<std::size_t> probe_cells;
  double symmetry_factor = 1;
  double standoff_m = 0; ///< clear_standoff_m(c): where the nose starts on the grid
  double t_shift_s = 0; ///< (standoff_m - case standoff) / V0: simulated time = history time + this
};

/// Nose-to-wall gap the rigid-plate model starts from: the case's standoff, raised to one cell
/// when it is smaller. A projectile inside the wall's cell layer would put gelatin mass on the
/// wall nodes, whose normal velocity is zero: that momentum would be lost before the impact
/// (2.9 % of m V0 with 10 mm cells and a 2 mm standoff). The histories' clock is shifted so that
/// t = 0 stays the case's start (the nose at the case's standoff), see RigidPlateModel::t_shift_s.
double clear_standoff_m(const Case& c);

/// Grid and boundaries from the case (margins, cell size, symmetry). InputError for coupled
/// targets (plate, half-ring: not available yet) and inconsistent set-ups.
RigidPlateModel make_rigid_plate_model(const Case& c);

/// Initial gelatin fraction per cell. `use_mesh`: from the Gmsh cylinder mesh (meshing/), else
/// by analytic sub-sampling (same result to sampling error, no Gmsh).
std::vector<double> projectile_fractions(const Case& c, const GridSpec& g, bool use_mesh);

struct SimulateOptions {
  double end_time_s = -1;        ///< < 0: the case's end time
  bool use_mesh = true;          ///< initial fractions from the Gmsh mesh
  bool keep_frames = false;      ///< pass frames to the observer
  euler::SolverOptions solver{}; ///< dt_safety / dt_min_fraction are taken from the case
};

/// Runs without writing files (calibration, tests). Throws SolverError on breakdown.
RunResult simulate(const Case& c, RunObserver& obs, const SimulateOptions& opt = {});

/// Full run writing `out_dir` (created). On a SolverError the histories and a summary with
/// status "failed" are written first, then the error is rethrown.
RunResult run_case(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs);

/// Rigid-plate observables from the histories (nondimensional, full-model equivalents).
struct RigidPlateMetrics {
  double peak_P_N = 0, peak_t_N = 0;
  double plateau_P_N = 0;   ///< mean centre P_N over t_N in [0.25, 0.75]
  double impulse_ratio = 0; ///< plate impulse / (m V0)
  double load_end_t_N = 0;  ///< last t_N with F_N above 10 % of its steady value (2)
  double energy_error_rel = 0;
};
RigidPlateMetrics rigid_plate_metrics(const History& h);

} // namespace si::driver
