// The subcommands of `vtolsim`, one file each. Each registers itself on the app and sets
// the exit code it wants through the returned int of its callback (see main.cpp).
#pragma once

#include <CLI/CLI.hpp>

namespace vtol::cli {

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
// A run failed (diverged, ground-impact, left-envelope, timeout), or writing failed.
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;   // bad scene, table, log or options; a refused output path
inline constexpr int kExitNotLanded = 3;  // a touchdown judged hard-landing or crashed

// The footer of every --help: the exit codes.
inline constexpr const char* kHelpFooter =
    "Exit codes: 0 success; 1 a run failed (diverged, ground-impact, left-envelope, timeout) "
    "or writing failed (disk full; previous outputs intact); 2 bad input or a refused output "
    "path (nothing written); 3 a touchdown judged hard-landing or crashed; 128+N ended by "
    "signal N. vtolsim replaces only files it wrote itself "
    "(docs/OUTPUTS.md).";

// Parses the command line, which runs the subcommand's callback, and returns the exit code
// it set (kExitBadInput for bad options; 0 for --help). Every floating-point option of every
// subcommand is first given the FiniteNumber() check (cli/common.h). Call at the end of
// main().
int RunApp(CLI::App& app, int argc, char** argv, const int& exit_code);

// Each Add*Command registers a subcommand; its callback stores its exit code in *exit_code.
void AddRunCommand(CLI::App& app, int* exit_code);
void AddTable4Command(CLI::App& app, int* exit_code);
void AddCompareCommand(CLI::App& app, int* exit_code);
void AddGainsCommand(CLI::App& app, int* exit_code);
void AddTrimCommand(CLI::App& app, int* exit_code);
void AddLinearizeCommand(CLI::App& app, int* exit_code);
void AddPlotCommand(CLI::App& app, int* exit_code);
void AddSceneKeysCommand(CLI::App& app, int* exit_code);
void AddSweepCommand(CLI::App& app, int* exit_code);
void AddMergeCommand(CLI::App& app, int* exit_code);
void AddReportCommand(CLI::App& app, int* exit_code);
void AddRenderCommand(CLI::App& app, int* exit_code);  // vtolsim-render's only command

}  // namespace vtol::cli
