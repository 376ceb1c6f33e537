#include "commands.hpp"
#include "core/error.hpp"

namespace si::cli {

void add_threshold_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("threshold", "not implemented yet");
  cmd->callback([] { throw si::InputError("", 0, "", "'threshold' is not implemented yet"); });
}

} // namespace si::cli
