#include "cli/commands.h"
namespace vtol::cli {
void AddRunCommand(CLI::App& app, int* exit_code) {
  app.add_subcommand("run", "(not yet implemented)")->callback([exit_code] { *exit_code = kExitFailure; });
}
}  // namespace vtol::cli
