#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'calibrate' is not implemented yet"); });
}

} // namespace si::cli
