#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_plot_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plot", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'plot' is not implemented yet"); });
}

} // namespace si::cli
