#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'render' is not implemented yet"); });
}

} // namespace si::cli
