// vtolsim plot: the report's figures from our runs and from its tables, drawn by gnuplot.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/vehicle_file.h"
#include "plot/compare_plots.h"
#include "plot/nominal_plots.h"
#include "plot/overlay_plots.h"
#include "plot/run_plots.h"
#include "plot/study_files.h"
#include "plot/study_plots.h"
#include "plot/table4_plots.h"
#include "plot/trim_plots.h"
#include "sim/guidance_setup.h"
#include "sim/model.h"

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

struct PlotCommandOptions {
  std::vector<std::string> run_dirs;
  bool tables = false;
  bool nominal = false;
  std::string table4_json;
  std::string runs_dir;
  std::string out_dir = "plots";
  bool out_given = false;  // --out with run directories: they are overlaid into it
  std::string gnuplot = "gnuplot";
  DataOption data;
  OutputOptions output;
};

void Report(const std::vector<fs::path>& files, const fs::path& where) {
  if (files.empty()) {
    // A study none of whose cases was flown, say.
    fmt::print("nothing to draw in {}\n", where.string());
    return;
  }
  fmt::print("wrote {} files into {}:", files.size(), where.string());
  for (const fs::path& f : files) {
    if (f.extension() == ".png") fmt::print(" {}", f.stem().string());
  }
  fmt::print(" (.png, .svg)\n");
}

// The logs of the runs in `runs_dir` (one directory per scene, as `vtolsim run --out
// DIR/<scene>` writes them), for the Table 4 contact sheet.
std::map<std::string, plot::RunLog> LogsUnder(const fs::path& runs_dir,
                                              const std::vector<plot::Table4Run>& runs) {
  if (!fs::is_directory(runs_dir)) throw InputError(runs_dir, 0, "not a directory of runs");
  std::map<std::string, plot::RunLog> logs;
  for (const plot::Table4Run& r : runs) {
    const fs::path log = runs_dir / r.scene / "log.csv";
    if (fs::exists(log)) logs.emplace(r.scene, plot::RunLog::Read(log));
  }
  if (logs.empty()) throw InputError(runs_dir, 0, "holds no <scene>/log.csv of the Table 4 runs");
  return logs;
}

int Plot(const PlotCommandOptions& o) {
  if (o.run_dirs.empty() && !o.tables && !o.nominal && o.table4_json.empty()) {
    throw InputError("nothing to plot: give RUN_DIR, --tables, --nominal or --table4 FILE");
  }
  if (!o.runs_dir.empty() && o.table4_json.empty()) {
    throw InputError("--runs only goes with --table4 FILE");
  }
  const plot::PlotOptions options{o.gnuplot};
  plot::CheckGnuplot(options);
  const sim::SimModel model = io::LoadDefaultModel(o.data.Resolve());
  // Every output is checked before anything is drawn. The figures of a run go into its
  // directory beside the log; the others into --out, an output directory of its own, as
  // one output named by what was drawn (so `plot --tables` replaces only those figures).
  // With --out, the run directories are overlaid into it instead, each left as it is.
  const bool overlay = o.out_given && !o.run_dirs.empty();
  std::vector<std::unique_ptr<base::OutputSet>> run_outputs;
  std::vector<fs::path> run_dirs;  // each once
  for (const std::string& dir : o.run_dirs) {
    const fs::path canonical = fs::weakly_canonical(dir);
    if (std::find(run_dirs.begin(), run_dirs.end(), canonical) != run_dirs.end()) continue;
    run_dirs.push_back(canonical);
    if (overlay) {
      if (!fs::exists(canonical / "log.csv")) {
        throw InputError(dir, 0,
                         "not a run directory (no log.csv): `plot RUN_DIR... --out DIR` overlays "
                         "runs only");
      }
      continue;
    }
    run_outputs.push_back(std::make_unique<base::OutputSet>(
        dir, "plot", base::Placement::kIntoDirectory, o.output.policy()));
  }
  std::string drawn;
  if (overlay) drawn += " --overlay";
  if (o.tables) drawn += " --tables";
  if (o.nominal) drawn += " --nominal";
  if (!o.table4_json.empty()) drawn += " --table4";
  std::optional<base::OutputSet> figures;
  if (!drawn.empty()) {
    figures.emplace(o.out_dir, "plot" + drawn, base::Placement::kOwnDirectory, o.output.policy());
  }
  for (std::size_t i = 0; i < run_outputs.size(); ++i) {
    // A `vtolsim compare` directory holds compare.csv; a study, study.json and cases.csv;
    // a run directory, log.csv.
    const fs::path& dir = run_outputs[i]->dir();
    const fs::path& into = run_outputs[i]->staging();
    const auto files = fs::exists(dir / "compare.csv")
                           ? plot::WriteComparePlots(dir, into, model.schedule, options)
                       : plot::IsStudyDirectory(dir)
                           ? plot::WriteStudyPlots(dir, into, options)
                           : plot::WriteRunPlots(dir, into, model.schedule, options);
    run_outputs[i]->Commit();
    Report(files, dir);
  }
  if (!figures) return kExitOk;
  const fs::path& into = figures->staging();
  std::vector<fs::path> files;
  const auto add = [&](const std::vector<fs::path>& more) {
    files.insert(files.end(), more.begin(), more.end());
  };
  if (overlay) add(plot::WriteOverlayPlots(run_dirs, into, options));
  if (o.tables) add(plot::WriteTrimPlots(into, model.trim, options));
  if (o.nominal) {
    // Beside Table 3: the synthesized schedule (eqs. 14, 18-19) and the whole nominal of
    // Figure 5 down to touchdown, sampled in time.
    const guidance::NominalTrajectory nominal;
    const guidance::GuidanceSchedule synthesized = guidance::MakeSynthesizedSchedule(
        nominal, sim::SynthesizeApproachGains(nominal, model.weights));
    plot::NominalPath path{"nominal to touchdown (synthesis)", {}, {}, {}};
    for (double t = 0; t <= nominal.duration_s(); t += 0.5) {
      const guidance::NominalState n = nominal.AtTime(t);
      path.x_m.push_back(n.x_m);
      path.h_m.push_back(-n.z_m);
      path.speed_mps.push_back(std::hypot(n.vx_mps, n.vz_mps));
    }
    add(plot::WriteNominalPlots(into, model.schedule,
                                {&synthesized, "synthesized (eqs. 14, 18-19)",
                                 "nominal at the synthesized schedule's points"},
                                path, options));
  }
  if (!o.table4_json.empty()) {
    const std::map<std::string, plot::RunLog> logs =
        o.runs_dir.empty() ? std::map<std::string, plot::RunLog>{}
                           : LogsUnder(o.runs_dir, plot::ReadTable4Json(o.table4_json));
    add(plot::WriteTable4Plots(into, o.table4_json, logs, model.schedule, options));
  }
  figures->Commit();
  Report(files, o.out_dir);
  return kExitOk;
}

}  // namespace

void AddPlotCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<PlotCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Draw the report's figures as PNG and SVG (with gnuplot): a run's, the tables', "
      "the nominal's, Table 4's");
  cmd->add_option("run_dir", opts->run_dirs,
                  "Run directories (from `vtolsim run --out DIR`): redraws DIR/altitude, vx, vz "
                  "and approach from DIR/log.csv, as TR-64 Figures 9-23, and DIR/history (the "
                  "time histories, control limits as bands). A `vtolsim compare` "
                  "directory gets DIR/compare from DIR/compare.csv; a `vtolsim sweep` study "
                  "directory its histograms, scatter, envelope and grid figures "
                  "(docs/STUDIES.md). With --out, the runs are drawn together instead: "
                  "OUT/overlay (against range) and OUT/overlay_history (against time), one "
                  "legend entry per run, named by its scene")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--tables", opts->tables,
                "Figures B-1..B-4: trim values and derivatives of Tables B-II..B-IV vs forward "
                "speed, in the report's units");
  cmd->add_flag("--nominal", opts->nominal,
                "Figures 5-8 of the stored nominal (Table 3): altitude vs range, speed vs "
                "altitude, gains C_Vx and C_Vz vs range");
  cmd->add_option("--table4", opts->table4_json,
                  "A `vtolsim table4 --json` file: bar chart of our terminal errors beside the "
                  "report's (table4_errors)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--runs", opts->runs_dir,
                  "With --table4: a directory of run directories named by scene "
                  "(DIR/run11-high50/log.csv ...) for the altitude contact sheet "
                  "(table4_altitude)");
  CLI::Option* out = cmd->add_option(
      "--out", opts->out_dir,
      "Where --tables, --nominal, --table4 and the overlay of RUN_DIRs write (default: "
      "plots/)");
  cmd->add_option("--gnuplot", opts->gnuplot,
                  "The gnuplot program, with the pngcairo and svg terminals (default: gnuplot "
                  "on PATH; Debian package gnuplot-nox)");
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->footer(
      "Examples:\n"
      "  vtolsim run scenes/run11-high50.toml --out runs/run11 && vtolsim plot runs/run11\n"
      "  vtolsim plot --tables --nominal --out plots\n"
      "  vtolsim plot runs/run11-high50 runs/run12-low50 --out plots/high-low  (overlay)\n"
      "  vtolsim table4 --json t4.json && vtolsim plot --table4 t4.json --out plots\n"
      "Files appear whole or not at all, and only files vtolsim wrote are replaced; a missing "
      "gnuplot is exit code 2.");
  cmd->callback([opts, exit_code, out] {
    opts->out_given = out->count() > 0;
    *exit_code = Guarded([&] { return Plot(*opts); });
  });
}

}  // namespace vtol::cli
