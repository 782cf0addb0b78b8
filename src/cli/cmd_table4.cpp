#include "cli/commands.h"
namespace vtol::cli {
void AddTable4Command(CLI::App& app, int* exit_code) {
  app.add_subcommand("table4", "(not yet implemented)")->callback([exit_code] { *exit_code = kExitFailure; });
}
}  // namespace vtol::cli
