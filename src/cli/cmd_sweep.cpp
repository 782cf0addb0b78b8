// vtolsim sweep SPEC.toml: fly every case of a study spec (a grid, a Monte Carlo, or both),
// or one shard of them, or one case again with its full log.
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "plot/gnuplot_process.h"
#include "plot/study_plots.h"
#include "study/case_directory.h"
#include "study/run_study.h"

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string spec_path;
  std::string out_dir;
  JobsOption jobs;
  std::string shard;
  std::optional<std::uint64_t> case_index;
  std::uint64_t keep_worst = 0;
  std::string worst_by;
  std::vector<std::string> settings;
  bool no_plots = false;
  DataOption data;
  OutputOptions output;
};

// `--case N`: the case flown again into its own run directory.
int FlyOneCase(const SweepOptions& o, const sim::SimModel& model, const fs::path& data_dir,
               const study::StudyInputs& study) {
  const std::uint64_t total = study::CaseCount(study.spec);
  const std::uint64_t i = *o.case_index;
  if (i >= total) {
    throw InputError(fmt::format("--case {}: the study has cases 0 to {}", i, total - 1));
  }
  const fs::path out_dir = o.out_dir.empty()
                               ? fs::path("runs") / (fs::path(o.spec_path).stem().string() + "-" +
                                                     study::CaseDirectoryName(i))
                               : fs::path(o.out_dir);
  base::OutputSet out(out_dir, "case", base::Placement::kOwnDirectory, o.output.policy());
  const std::string row = study::WriteCaseDirectory(out.staging(), model, data_dir, study,
                                                    fs::path(o.spec_path).filename().string(), i);
  out.Commit();
  fmt::print("case {} of {}: its row of cases.csv is\n{}  wrote {}\n", i,
             fs::path(o.spec_path).filename().string(), row, out_dir.string());
  return kExitOk;
}

// study.json's record: what makes the study this one, so that its shards can be checked.
study::StudyRecord SweepRecord(const SweepOptions& o, const fs::path& data_dir,
                               const study::StudyInputs& study,
                               const std::optional<study::Shard>& shard) {
  study::StudyRecord record = study::DescribeStudy(study, data_dir, o.spec_path, o.settings);
  if (!o.worst_by.empty()) study::CheckWorstColumn(o.worst_by);
  if (o.keep_worst > 0) {
    if (o.worst_by.empty()) throw InputError("--keep-worst needs --by COLUMN (a cases.csv output)");
    record.keep_worst = study::WorstPolicy{o.keep_worst, o.worst_by};
  }
  record.shard = shard;
  return record;
}

int Sweep(const SweepOptions& o) {
  const fs::path data_dir = o.data.Resolve();
  const study::StudyInputs study =
      study::PrepareStudy(data_dir, study::LoadStudySpec(o.spec_path), o.settings);
  const sim::SimModel& model = study.model;
  if (o.case_index) return FlyOneCase(o, model, data_dir, study);
  std::optional<study::Shard> shard;
  if (!o.shard.empty()) shard = study::ParseShard(o.shard);
  // A whole study is plotted (a shard, by its merge): gnuplot is checked before flying.
  const bool plots = !o.no_plots && !shard;
  if (plots) plot::CheckGnuplot({});
  const study::StudyRecord record = SweepRecord(o, data_dir, study, shard);
  const std::string stem = fs::path(o.spec_path).stem().string();
  const fs::path out_dir = !o.out_dir.empty() ? fs::path(o.out_dir)
                           : !shard           ? fs::path("runs") / stem
                                    : fs::path("runs") / fmt::format("{}-shard-{}-of-{}", stem,
                                                                     shard->index, shard->count);
  base::OutputSet out(out_dir, "sweep", base::Placement::kOwnDirectory, o.output.policy());
  fmt::print("{}: {} cases of {}{}\n", record.spec_name, record.cases, study.spec.base.string(),
             shard ? fmt::format(", shard {}", o.shard) : "");
  // A progress line on a terminal, nothing otherwise (logs and CI stay quiet).
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const auto progress = [&](std::uint64_t done, const study::StudyCounts& so_far) {
    if (!terminal) return;
    const double rate = static_cast<double>(done) / std::max(seconds(), 1e-9);
    fmt::print(stderr, "\rsweep: {}/{} cases  {:.0f}/s  ETA {:.0f} s  {} failed   ", done,
               so_far.cases, rate, static_cast<double>(so_far.cases - done) / std::max(rate, 1e-9),
               so_far.failed);
    if (done == so_far.cases) fmt::print(stderr, "\n");
  };
  const study::StudyCounts counts = study::WriteStudy(study, record, o.spec_path, data_dir,
                                                      out.staging(), o.jobs.count, progress);
  if (plots) plot::WriteStudyPlots(out.staging(), out.staging());
  out.Commit();
  for (const std::string& why : counts.refusals) fmt::print(stderr, "vtolsim: warning: {}\n", why);
  std::string statuses;
  for (const auto& [status, n] : counts.by_status) {
    statuses += fmt::format("{}{} {}", statuses.empty() ? "" : ", ", n, status);
  }
  fmt::print("  {} in {:.1f} s\n  wrote {}\n", statuses, seconds(), out_dir.string());
  return kExitOk;  // the cases' statuses are the study's results, not its failure
}

}  // namespace

void AddSweepCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Fly every case of a study spec (a grid and/or a Monte Carlo; docs/STUDIES.md) and write "
      "DIR/cases.csv (a row per case), stats.json (statistics), envelope.csv (percentile bands "
      "along range), stations.csv, their figures (PNG, SVG), spec.toml, base.toml and "
      "study.json; or one shard of the cases (--shard, then vtolsim merge), or one case again "
      "with its log (--case)");
  cmd->add_option("spec", opts->spec_path, "Study spec (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out_dir,
                  "Output directory: new, empty, or written by vtolsim (default: runs/<spec "
                  "name>, runs/<spec name>-shard-K-of-N, runs/<spec name>-case-NNNN)");
  opts->jobs.AddTo(cmd);
  cmd->add_option("--shard", opts->shard,
                  "Fly only every N-th case, from case K-1 on (K from 1 to N), into a shard "
                  "directory for `vtolsim merge`, e.g. --shard $SLURM_ARRAY_TASK_ID/8");
  CLI::Option* one_case =
      cmd->add_option("--case", opts->case_index,
                      "Fly case N alone again with its full log (a run directory, and case.csv: "
                      "its row of cases.csv)");
  cmd->add_option("--keep-worst", opts->keep_worst,
                  "Fly the K worst cases again and keep their logs in DIR/worst/case-NNNN");
  cmd->add_option("--by", opts->worst_by,
                  "The cases.csv column --keep-worst ranks by, largest |value| first (e.g. "
                  "touchdown.vz_mps, terminal.dh_m)");
  cmd->add_option("--set", opts->settings,
                  "Override a key of the base scene for every case, KEY=VALUE (as for run)");
  cmd->add_flag("--no-plots", opts->no_plots,
                "Skip the figures of a whole study (DIR/hist_*, scatter_dh_dvz, envelope, ... "
                ".png/.svg; docs/STUDIES.md; they need gnuplot)");
  one_case->excludes("--shard")->excludes("--keep-worst")->excludes("--by");
  cmd->get_option("--by")->needs("--keep-worst");
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Sweep(*opts); }); });
}

}  // namespace vtol::cli
