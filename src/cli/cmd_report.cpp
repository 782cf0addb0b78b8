// vtolsim report: a run's or a study's directory as one self-contained HTML page for a
// review (docs/REPORT.md), written into the directory as report.html.
#include <fmt/core.h>

#include <memory>

#include "base/checked_file.h"
#include "base/output_set.h"
#include "base/version.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "report/report_inputs.h"
#include "report/report_page.h"

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

struct ReportCommandOptions {
  std::string dir;
  OutputOptions output;
};

int Report(const ReportCommandOptions& o) {
  // The output is checked first (report.html new, or vtolsim's), then the files read, so a
  // refusal or a bad file leaves nothing behind.
  base::OutputSet out(o.dir, "report", base::Placement::kIntoDirectory, o.output.policy());
  const fs::path staged = out.Stage("report.html");
  const report::ReportInputs in = report::ReadReportInputs(
      o.dir, fmt::format("vtolsim {} (commit {})", base::Version(), base::GitCommit()));
  base::WriteWholeFile(staged, report::ReportPage(in));
  out.Commit();
  std::size_t embedded = 0;
  for (const report::Video& v : in.videos) embedded += v.mp4 ? 1 : 0;
  fmt::print("wrote {}: {} figures, {} videos ({} embedded, {} linked)\n",
             (fs::path(o.dir) / "report.html").string(), in.figures.size(), in.videos.size(),
             embedded, in.videos.size() - embedded);
  return kExitOk;
}

}  // namespace

void AddReportCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<ReportCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write DIR/report.html: a run's or a study's figures, summary, scene, provenance and "
      "video in one self-contained page for a browser");
  cmd->add_option("dir", opts->dir,
                  "A run directory (summary.json: `vtolsim run`, `sweep --case`) or a study "
                  "directory (study.json, cases.csv: `vtolsim sweep`, `merge`)")
      ->required()
      ->check(CLI::ExistingDirectory);
  opts->output.AddTo(cmd);
  cmd->footer(
      "The page needs no server and no network: every *.svg figure of DIR is embedded (as a "
      "data: image, so no figure's markup can run script), the summary table holds "
      "summary.json's numbers as written, and every text from the files is escaped. A run "
      "shows every leaf of summary.json, scene.toml and the provenance; a study, stats.json "
      "(counts, CEP, a row per column), worst/worst.csv, spec.toml, base.toml and "
      "study.json. Each *.mp4 of DIR of at most 16 MiB is embedded; a larger one is linked "
      "by its file name and plays while the page lies beside it. Draw the figures first "
      "(`vtolsim plot DIR`; `run` and `sweep` draw them unless --no-plots). report.html is "
      "replaced only if vtolsim wrote it (docs/OUTPUTS.md).\n"
      "Examples:\n"
      "  vtolsim run scenes/run24-updraft5.toml --out runs/run24 && vtolsim report runs/run24\n"
      "  vtolsim sweep studies/mc1000.toml --out mc && vtolsim report mc");
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Report(*opts); }); });
}

}  // namespace vtol::cli
