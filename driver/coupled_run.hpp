#pragma once
// Coupled runs (target kinds plate and half_ring): shell target (Fabric58, fixed edges or edge
// springs) + Euler gelatin around the projectile, advanced by si::coupling::CoupledStepper
// (docs/coupling.md). Writes case.toml, histories.csv, summary.json and results.pvd frames.
#include "core/case.hpp"
#include "core/run.hpp"
#include "coupling/coupling.hpp"
#include "driver/run_case.hpp"

#include <array>
#include <filesystem>

namespace si::driver {

/// Penetration criterion (docs/coupling.md, docs/threshold.md): a through-hole (a connected
/// cluster of eroded elements, at least kMinHoleElements of them, connected through shared nodes)
/// AND more than this fraction of the projectile mass gone through at the end of the run: beyond
/// the target's back face and moving away from it, or out through the grid's bottom face.
inline constexpr double kPenetrationMassFraction = 0.05;
inline constexpr long long kMinHoleElements = 1;

/// End rule "momentum" ([run] end_rule, docs/threshold.md): the run lasts at least
/// kEndMinTransits l / V0 (l projectile length, V0 impact speed), then stops as soon as the
/// gelatin momentum still moving toward the target (-z; gelatin not beyond the back face, each
/// cell's share max(0, -m u_z)) is below kEndMomentumFraction m V0, and at kEndMaxTransits l / V0
/// at the latest.
inline constexpr double kEndMinTransits = 2.5;
inline constexpr double kEndMaxTransits = 6.0;
inline constexpr double kEndMomentumFraction = 0.01;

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

/// Eroded-element clusters (connected through shared nodes) and their areas in the initial
/// configuration: the holes of the verdict (docs/threshold.md).
/// The Euler grid a coupled run uses (x >= 0 / y >= 0 on a symmetric model's planes); z = 0 (the
/// impact point) is a node plane. InputError for a cell size outside (0, 0.05] m or over 4e8 cells.
GridSpec coupled_grid(const Case& c);

/// The symmetry planes (x = 0, y = 0) of a coupled model from euler.symmetry; InputError when
/// the impact is not on them (off-centre aim point, half-ring side impact).
std::array<bool, 2> symmetry_planes(const Case& c);

struct HoleStats {
  long long clusters = 0, largest_elements = 0;
  double area_m2 = 0, largest_m2 = 0; ///< all eroded elements; the largest cluster
};
/// With symmetry `planes`, the counts and areas are the whole target's: a cluster touching a
/// plane continues in the mirrored part, one that does not has mirrored copies.
HoleStats eroded_clusters(const shell::ShellSolver& s, std::array<bool, 2> planes = {false, false});

/// Runs a plate or half_ring case. InputError for other target kinds. On a SolverError the
/// histories and a summary with status "failed" are written, then the error is rethrown.
RunResult run_coupled_case(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs,
                           const CoupledRunOptions& opt = {});

} // namespace si::driver
