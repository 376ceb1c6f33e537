#pragma once
// One function per sub-command; each lives in cmd_<name>.cpp and registers its own options.
// A sub-command's callback throws si::InputError for bad input (exit 2) and si::SolverError when
// the run cannot continue (exit 3); main() turns them into one message line.
#include <CLI/CLI.hpp>

namespace si::cli {

void add_info_command(CLI::App& app);
void add_mesh_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_threshold_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_history_command(CLI::App& app);
void add_line_command(CLI::App& app);

} // namespace si::cli
