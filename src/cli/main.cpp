// vtolsim: automatic longitudinal guidance for a VTOL aircraft (TR-64), on the command line.
#include <CLI/CLI.hpp>
#include <string_view>

#include "base/manifest.h"
#include "base/temporaries.h"
#include "base/version.h"
#include "cli/commands.h"
#include "cli/renderer_process.h"

int main(int argc, char** argv) {
#ifdef VTOL_HAVE_RENDER
  // The renderer is a program of its own (cli/renderer_process.h): become it, before this
  // process has set up anything of its own.
  if (argc > 1 && std::string_view(argv[1]) == "render") {
    return vtol::cli::ExecRenderer(argc, argv);
  }
#endif
  // Before any thread starts: SIGINT and SIGTERM remove temporaries before the process ends.
  vtol::base::InstallSignalCleanup();
  vtol::base::SetInvocation(argc, argv);
  CLI::App app{
      "vtolsim: the TR-64 guided approach of the YHC-1A tandem-rotor helicopter, simulated"};
  app.set_version_flag(
      "--version", "vtolsim " + vtol::base::Version() + " (commit " + vtol::base::GitCommit() + ")",
      "Print the version and the git commit it was built from, and exit");
  app.require_subcommand(1);
  app.footer(vtol::cli::kHelpFooter);
  int exit_code = vtol::cli::kExitOk;
  vtol::cli::AddRunCommand(app, &exit_code);
  vtol::cli::AddTable4Command(app, &exit_code);
  vtol::cli::AddCompareCommand(app, &exit_code);
  vtol::cli::AddSweepCommand(app, &exit_code);
  vtol::cli::AddMergeCommand(app, &exit_code);
  vtol::cli::AddGainsCommand(app, &exit_code);
  vtol::cli::AddTrimCommand(app, &exit_code);
  vtol::cli::AddLinearizeCommand(app, &exit_code);
  vtol::cli::AddPlotCommand(app, &exit_code);
  vtol::cli::AddReportCommand(app, &exit_code);
  vtol::cli::AddSceneKeysCommand(app, &exit_code);
#ifdef VTOL_HAVE_RENDER
  // Listed in --help; never parsed here (see the top of main).
  app.add_subcommand("render",
                     "Render the approach of a logged run to an H.264 MP4 and/or PNG frames "
                     "(vtolsim-render; see vtolsim render --help)");
#endif
  return vtol::cli::RunApp(app, argc, argv, exit_code);
}
