// vtolsim sweep SPEC.toml: fly every case of a study spec (a grid, a Monte Carlo, or both)
// and write DIR/cases.csv, one row per case, with DIR/spec.toml, the spec it came from.
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "base/checked_file.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "study/run_study.h"
#include "study/spec.h"

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string spec_path;
  std::string out_dir;
  int jobs = 0;
  std::vector<std::string> settings;
  DataOption data;
  OutputOptions output;
};

int Sweep(const SweepOptions& o) {
  const study::StudySpec spec = study::LoadStudySpec(o.spec_path);
  const sim::SimModel model = sim::LoadModel(o.data.Resolve());
  const fs::path out_dir =
      o.out_dir.empty() ? fs::path("runs") / fs::path(o.spec_path).stem() : fs::path(o.out_dir);
  base::OutputSet out(out_dir, "sweep", base::Placement::kOwnDirectory, o.output.policy());
  base::WriteWholeFile(out.Stage("spec.toml"), base::ReadWholeFile(o.spec_path, "study spec"));
  const std::uint64_t total = study::CaseCount(spec);
  fmt::print("{}: {} cases of {}\n", fs::path(o.spec_path).filename().string(), total,
             spec.base.string());
  // A progress line on a terminal, nothing otherwise (logs and CI stay quiet).
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [&](std::uint64_t done, std::uint64_t all) {
    if (!terminal) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = static_cast<double>(done) / std::max(s, 1e-9);
    fmt::print(stderr, "\rsweep: {}/{} cases  {:.0f}/s  ETA {:.0f} s   ", done, all, rate,
               static_cast<double>(all - done) / std::max(rate, 1e-9));
    if (done == all) fmt::print(stderr, "\n");
  };
  const study::StudyCounts counts =
      study::RunStudy(model, spec, o.settings, out.Stage("cases.csv"), o.jobs, progress);
  out.Commit();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& why : counts.refusals) fmt::print(stderr, "vtolsim: warning: {}\n", why);
  std::string statuses;
  for (const auto& [status, n] : counts.by_status) {
    statuses += fmt::format("{}{} {}", statuses.empty() ? "" : ", ", n, status);
  }
  fmt::print("  {} in {:.1f} s\n  wrote {}\n", statuses, seconds, out_dir.string());
  return kExitOk;  // the cases' statuses are the study's results, not its failure
}

}  // namespace

void AddSweepCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Fly every case of a study spec (a grid and/or a Monte Carlo; docs/STUDIES.md) and write "
      "DIR/cases.csv, one row per case, and DIR/spec.toml");
  cmd->add_option("spec", opts->spec_path, "Study spec (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out_dir,
                  "Output directory: new, empty, or written by vtolsim (default: runs/<spec "
                  "name>)");
  cmd->add_option("--jobs,-j", opts->jobs, "Parallel runs (default: one per core)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", opts->settings,
                  "Override a key of the base scene for every case, KEY=VALUE (as for run)");
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Sweep(*opts); }); });
}

}  // namespace vtol::cli
