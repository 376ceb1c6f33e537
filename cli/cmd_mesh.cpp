#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_mesh_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("mesh", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'mesh' is not implemented yet"); });
}

} // namespace si::cli
