#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'info' is not implemented yet"); });
}

} // namespace si::cli
