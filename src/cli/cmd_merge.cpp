// vtolsim merge OUT SHARD_DIR...: the shards of one study (sweep --shard K/N, e.g. the tasks
// of a Slurm job array) put back together into what the unsharded sweep writes.
#include <fmt/core.h>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "plot/gnuplot_process.h"
#include "plot/study_plots.h"
#include "study/merge.h"
#include "study/study_results.h"

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::string out_dir;
  std::vector<std::string> shard_dirs;
  bool no_plots = false;
  DataOption data;
  OutputOptions output;
};

int Merge(const MergeOptions& o) {
  const std::vector<fs::path> shards(o.shard_dirs.begin(), o.shard_dirs.end());
  const study::ShardSet set = study::CheckShards(shards, o.out_dir);
  if (!o.no_plots) plot::CheckGnuplot({});  // before the worst cases are flown again
  const fs::path data_dir = o.data.Resolve();
  // The study as the shards flew it: their spec and base scene (the same bytes in each).
  const fs::path& first = set.by_index.front();
  study::StudySpec spec = study::LoadStudySpec(first / "spec.toml");
  spec.base = first / "base.toml";
  const study::StudyInputs study = study::PrepareStudy(data_dir, spec, set.study.settings);
  const sim::SimModel& model = study.model;
  // The worst cases are flown again and the envelope's nominal built here: by the build and
  // from the tables that flew the shards, or the merge would not be the sweep.
  const study::StudyRecord here = study::ThisBuild(model, data_dir);
  if (here.version != set.study.version || here.commit != set.study.commit) {
    throw InputError(fmt::format("merge: the shards were flown by vtolsim {} {}, this is {} {}",
                                 set.study.version, set.study.commit, here.version, here.commit));
  }
  if (here.table_sha256 != set.study.table_sha256) {
    throw InputError("merge: the shards were flown with other tables than " + data_dir.string() +
                     "'s (--data)");
  }
  base::OutputSet out(o.out_dir, "merge", base::Placement::kOwnDirectory, o.output.policy());
  study::WriteStudyDescription(out.staging(),
                               base::ReadWholeFile(first / "spec.toml", "study spec"),
                               study.base_text, set.study);
  study::MergeShardRows(set, out.staging());
  study::WriteStudyResults(out.staging(), model, data_dir, study, set.study);
  if (!o.no_plots) plot::WriteStudyPlots(out.staging(), out.staging());  // as sweep draws them
  out.Commit();
  fmt::print("merged {} shards of {} ({} cases)\n  wrote {}\n", shards.size(), set.study.spec_name,
             set.study.cases, o.out_dir);
  return kExitOk;
}

}  // namespace

void AddMergeCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Put the shards of one study (vtolsim sweep --shard K/N) back together: OUT gets what "
      "the unsharded sweep writes, byte for byte. Refuses shards of different specs, base "
      "scenes, settings or vtolsim builds, and a missing or doubled shard");
  cmd->add_option("out", opts->out_dir, "Output directory: new, empty, or written by vtolsim")
      ->required();
  cmd->add_option("shards", opts->shard_dirs, "The shard directories, all N of them, any order")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--no-plots", opts->no_plots,
                "Skip the study's figures (as for sweep; they need gnuplot)");
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Merge(*opts); }); });
}

}  // namespace vtol::cli
