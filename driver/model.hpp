#pragma once
// Case -> Model: the grids, meshes and solvers a case asks for, built once here and used by the
// runs AND by Studio's case preview (so the preview shows the grid the run will use).
#include "core/case.hpp"
#include "core/grid.hpp"
#include "core/mesh.hpp"
#include "core/run.hpp"
#include "coupling/coupling.hpp"
#include "euler/euler_solver.hpp"
#include "shell/shell_solver.hpp"

#include <array>
#include <memory>
#include <vector>

namespace si::driver {

/// The mirror planes (x = 0, y = 0) of a symmetric model: half keeps x >= 0, quarter x, y >= 0.
inline std::array<bool, 2> mirror_planes(Symmetry s) {
  return {s != Symmetry::none, s == Symmetry::quarter};
}
/// The copies of the model that make the whole target: 2 per mirror plane (1, 2 or 4).
inline double symmetry_factor(Symmetry s) {
  const auto p = mirror_planes(s);
  return (p[0] ? 2.0 : 1.0) * (p[1] ? 2.0 : 1.0);
}

/// Options of a run without files (calibration, tests) on a rigid plate.
struct SimulateOptions {
  double end_time_s = -1;        ///< < 0: the case's end time
  bool use_mesh = true;          ///< initial fractions from the Gmsh mesh
  bool keep_frames = false;      ///< pass frames to the observer
  euler::SolverOptions solver{}; ///< dt_safety / dt_min_fraction are taken from the case
};

struct CoupledRunOptions {
  double end_time_s = -1;  ///< < 0: the case's end time
  bool use_mesh = true;    ///< projectile fractions from the Gmsh cylinder mesh
  bool write_files = true; ///< false: no files (tests); out_dir is ignored
  /// Penalty coupling parameters (docs/coupling.md) beyond the case's [coupling] table, which
  /// always sets stiffness, volume fraction, damping and points per edge.
  coupling::CouplingOptions coupling{};
  /// Threaded kernels even on models below the solvers' parallel size limits (tests of thread
  /// independence on small models).
  bool force_parallel = false;
  /// Test hook: elements whose initial centroid lies within this x-y distance of the aim point
  /// start eroded (a pre-cut hole); <= 0: none.
  double precut_hole_radius_m = 0;
};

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
/// targets and inconsistent set-ups.
RigidPlateModel make_rigid_plate_model(const Case& c);

/// The Euler grid a coupled run uses (x >= 0 / y >= 0 on a symmetric model's planes); z = 0 (the
/// impact point) is a node plane. InputError for a cell size outside (0, 0.05] m or over 4e8 cells.
GridSpec coupled_grid(const Case& c);

/// The symmetry planes (x = 0, y = 0) of a coupled model from euler.symmetry; InputError when
/// the impact is not on them (off-centre aim point, half-ring side impact).
std::array<bool, 2> symmetry_planes(const Case& c);

/// Initial gelatin fraction per cell. `use_mesh`: from the Gmsh cylinder mesh (meshing/), else
/// by analytic sub-sampling (same result to sampling error, no Gmsh).
std::vector<double> projectile_fractions(const Case& c, const GridSpec& g, bool use_mesh);

/// `base` with the case's time-step safety factor and smallest step fraction.
euler::SolverOptions euler_options(const Case& c, euler::SolverOptions base);

/// The gelatin of the case as Euler material 0 (its EOS card, the case's density).
euler::MaterialModel gelatin_material(const Case& c);

/// Puts the projectile of `c` (where c says: the caller moves it first if it must) on a fresh
/// Euler grid, fills the rest with void, gives the gelatin its impact speed and initialises.
void place_projectile(euler::EulerSolver& s, const Case& c, const GridSpec& g, bool use_mesh);

/// A coupled run's model: the shell target (mesh, supports or springs, mirror constraints), the
/// Euler grid with the projectile, the coupled stepper, the probe nodes and the symmetry.
struct CoupledModel {
  ShellMesh mesh;
  GridSpec grid;
  std::unique_ptr<euler::EulerSolver> euler;
  std::unique_ptr<shell::ShellSolver> shell;
  std::unique_ptr<coupling::CoupledStepper> stepper;
  int probe_near = -1, probe_far = -1, probe_mid = -1;
  /// Outward in-plane normal of the boundary at each probe node (near, far, mid), initial
  /// configuration: the direction the paper's Fig. 12 resolves the boundary force along.
  std::array<std::array<double, 3>, 3> probe_normal{};
  /// Symmetry planes x = 0, y = 0 of the model and the share of the whole target it holds.
  std::array<bool, 2> planes{false, false};
  double sf = 1;
};

/// InputError for target kinds other than plate and half_ring; notes (material, symmetry) go to
/// the observer's log.
CoupledModel make_coupled_model(const Case& c, const CoupledRunOptions& opt, RunObserver& obs);

} // namespace si::driver
