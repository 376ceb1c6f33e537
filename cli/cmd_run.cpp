#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'run' is not implemented yet"); });
}

} // namespace si::cli
