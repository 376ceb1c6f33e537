#pragma once
// Coupled runs (target kinds plate and half_ring): shell target (Fabric58, fixed edges or edge
// springs) + Euler gelatin around the projectile, advanced by si::coupling::CoupledStepper
// (docs/coupling.md). Writes case.toml, histories.csv, summary.json and results.pvd frames.
#include "core/case.hpp"
#include "core/run.hpp"
#include "coupling/coupling.hpp"
#include "driver/run_case.hpp"

#include <filesystem>

namespace si::driver {

/// Penetration criterion (docs/coupling.md): a through-hole (at least one eroded element) AND
/// more than this fraction of the projectile mass beyond the target's back face at the end time.
inline constexpr double kPenetrationMassFraction = 0.05;

struct CoupledRunOptions {
  double end_time_s = -1;               ///< < 0: the case's end time
  bool use_mesh = true;                 ///< projectile fractions from the Gmsh cylinder mesh
  bool write_files = true;              ///< false: no files (tests); out_dir is ignored
  coupling::CouplingOptions coupling{}; ///< penalty coupling parameters (docs/coupling.md)
  /// Threaded kernels even on models below the solvers' parallel size limits (tests of thread
  /// independence on small models).
  bool force_parallel = false;
};

/// Runs a plate or half_ring case. InputError for other target kinds. On a SolverError the
/// histories and a summary with status "failed" are written, then the error is rethrown.
RunResult run_coupled_case(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs,
                           const CoupledRunOptions& opt = {});

} // namespace si::driver
