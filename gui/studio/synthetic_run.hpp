#pragma once
// A synthetic run with the solver's observer protocol: a plate whose damage grows from the impact
// point and a gelatin cylinder that flattens on it. It lets the app and its tests exercise the
// worker, pause, cancel, frames and plots when the real driver is unavailable, and it is the
// "demo" run of the app. Nothing in it is physics.
#include "core/case.hpp"
#include "core/frame.hpp"
#include "core/history.hpp"
#include "core/run.hpp"
#include "studio/run_controller.hpp"

#include <chrono>
#include <filesystem>

namespace si::studio {

struct SyntheticRunOptions {
  int cycles_per_output = 10;
  std::chrono::microseconds cycle_wall{500}; ///< wall time each fake cycle sleeps
  int max_elements_per_side = 24;
};

/// Square plate of n x n elements and side `side_m` at time fraction `s` in [0, 1], with the shell
/// solver's field names: damage_a, damage_b, damage_s, damage_mean, failed_layers, N_xx cell
/// fields, displacement point
/// field; elements with damage_mean = 1 eroded.
si::ShellFrame synthetic_shell(int n, double side_m, double s);
/// Small Euler grid with vf_gelatin of a cylinder flattening on the plate at time fraction s.
si::GridFrame synthetic_grid(const si::Case& c, double s);

/// Writes `out_dir/histories.csv` (time_s, contact_force_N, boundary_reaction_N, kinetic_energy_J,
/// internal_energy_J, total_energy_J) and calls the observer like the driver does.
void synthetic_run(const si::Case& c, const std::filesystem::path& out_dir,
                   si::RunObserver& observer, const SyntheticRunOptions& options = {});

RunFunction make_synthetic_run(SyntheticRunOptions options);

} // namespace si::studio
