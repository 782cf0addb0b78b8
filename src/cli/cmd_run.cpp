// vtolsim run SCENE.toml: fly one scene, write its log and summary.
#include <fmt/core.h>

#include <optional>

#include "base/input_error.h"
#include "base/log_schema.h"
#include "base/units.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/run_outputs.h"
#include "io/scene_file.h"
#include "plot/gnuplot_process.h"
#include "plot/run_plots.h"
#include "sim/run.h"
#ifdef VTOL_HAVE_RENDER
#include "base/executables.h"
#include "cli/renderer_process.h"
#include "cli/video_args.h"
#include "io/vehicle_file.h"
#endif

namespace vtol::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string scene_path;
  std::string out_dir;
  int log_every = 1;
  bool no_plots = false;
  std::string video_path;
#ifdef VTOL_HAVE_RENDER
  VideoArgs video;  // render's options (cli/video_args.h)
#endif
  SceneOverrides overrides;
  DataOption data;
  OutputOptions output;
};

// One phase's flying qualities as a row of PrintQualities' table.
void PrintQualities(const sim::PhaseQualities& p) {
  const double g = units::kGravity_mps2;
  const bool on_ground = p.phase == base::kOnGroundPhase;
  fmt::print(
      "    {:<18} {:7.2f} {:6.2f} {:6.2f} {:>8} {:6.2f} {:6.3f} ({:5.3f}) {:6.3f} ({:5.3f}) "
      "{:8.3f}\n",
      p.phase, p.t0_s, p.theta_min_deg, p.theta_max_deg,
      on_ground ? "-" : fmt::format("{:.2f}", p.theta_off_trim_max_deg), p.q_max_dps, p.ax_max_mps2,
      p.ax_max_mps2 / g, p.az_max_mps2, p.az_max_mps2 / g, p.jerk_max_mps3);
}

void PrintFlyingQualities(const sim::FlyingQualities& fq) {
  fmt::print(
      "  flying qualities: theta (deg), its largest distance from the trim attitude theta_o, "
      "|q| (deg/s), |a_x|, |a_z| (m/s^2, g), |jerk| (m/s^3)\n"
      "    {:<18} {:>7} {:>6} {:>6} {:>8} {:>6} {:>14} {:>14} {:>8}\n",
      "phase", "from s", "min", "max", "off trim", "|q|", "|a_x|", "|a_z|", "jerk");
  for (const sim::PhaseQualities& p : fq.phases) PrintQualities(p);
  PrintQualities(sim::AirborneQualities(fq));
}

void PrintResult(const sim::SceneDef& scene, const sim::RunResult& r) {
  fmt::print("{}: {}\n", scene.name, sim::ToString(r.status));
  if (!r.reason.empty()) fmt::print("  {}\n", r.reason);
  if (r.passed_stop_x) {
    const auto& e = r.terminal.errors;
    fmt::print(
        "  terminal at x = {:.1f} m, t = {:.2f} s: dh = {:+.3f} m, dVx = {:+.3f} m/s, "
        "dVz = {:+.3f} m/s\n",
        r.terminal.x_m, r.terminal.t_s, e.dh_m, e.dvx_mps, e.dvz_mps);
    if (scene.expect) {
      fmt::print(
          "  report (Table 4, run {}):    dh = {:+.3f} m, dVx = {:+.3f} m/s, dVz = "
          "{:+.3f} m/s\n",
          scene.report_run, scene.expect->dh_m, scene.expect->dvx_mps, scene.expect->dvz_mps);
    }
  }
  if (r.touchdown) {
    const auto& t = *r.touchdown;
    fmt::print(
        "  touchdown at x = {:+.2f} m, t = {:.2f} s: Vz {:.3f} m/s, Vx {:.3f} m/s, theta "
        "{:.2f} deg; peak gear load {:.1f} kN, tyres {:.1f} cm deep, bounce {:.1f} cm; {}: "
        "{}\n",
        t.x_m, t.t_s, t.vz_mps, t.vx_mps, t.theta_deg, t.peak_gear_load_N / 1000,
        t.max_penetration_m * 100, t.max_bounce_m * 100,
        t.rest_t_s > 0 ? fmt::format("at rest at t = {:.2f} s", t.rest_t_s) : "never at rest",
        sim::ToString(t.outcome));
  }
  fmt::print(
      "  fuel burned {:.2f} kg; collective on its limits {:.2f} s / {:.2f} s "
      "(min/max); stick {:.2f} s / {:.2f} s; commands V_xc {:.2f} s / {:.2f} s, V_zc {:.2f} s / "
      "{:.2f} s; outside tables {:.2f} s\n",
      r.fuel_burned_kg, r.limits.collective_min_s, r.limits.collective_max_s,
      r.limits.longitudinal_min_s, r.limits.longitudinal_max_s, r.limits.vxc_min_s,
      r.limits.vxc_max_s, r.limits.vzc_min_s, r.limits.vzc_max_s, r.envelope.seconds_outside);
  PrintFlyingQualities(r.flying_qualities);
}

int Run(const RunOptions& o) {
#ifdef VTOL_HAVE_RENDER
  if (!o.video_path.empty()) o.video.Check(true);  // what the options alone refuse, first
#endif
  const sim::SceneDef scene = io::LoadSceneWith(o.scene_path, o.overrides.Settings());
  const fs::path data_dir = o.data.Resolve();
  const sim::SimModel model = io::LoadSceneModel(data_dir, scene);
  const io::Provenance provenance = io::MakeProvenance(model, data_dir, scene);
  // Everything is checked before flying: gnuplot, ffmpeg, and every output path.
  if (!o.no_plots) plot::CheckGnuplot({});
  const fs::path out_dir =
      o.out_dir.empty() ? DefaultOutputDir("runs/", scene, o.scene_path) : fs::path(o.out_dir);
  base::OutputSet out(out_dir, "run", base::Placement::kOwnDirectory, o.output.policy());
  for (const std::string& file : io::RunFileNames()) out.Stage(file);
  std::optional<FileTarget> video;
#ifdef VTOL_HAVE_RENDER
  if (!o.video_path.empty()) {
    if (!base::FindExecutable(o.video.ffmpeg)) {
      throw InputError(fmt::format(
          "--video needs ffmpeg ('{}' is not an executable on PATH; Debian: apt-get install "
          "ffmpeg)",
          o.video.ffmpeg));
    }
    video.emplace(o.video_path, &out, o.output.policy());
  }
#endif
  const sim::RunResult result = sim::RunScene(model, scene);
  for (const auto& w : result.warnings) fmt::print(stderr, "vtolsim: warning: {}\n", w);
  PrintResult(scene, result);
  io::WriteRunFiles(out.staging(), model, scene, result, o.log_every, provenance);
  if (!o.no_plots) {
    const auto files = plot::WriteRunPlots(out.staging(), out.staging());
    fmt::print("  plots: {} files (altitude, vx, vz, approach, history; .png and .svg)\n",
               files.size());
  }
#ifdef VTOL_HAVE_RENDER
  if (video) {
    RenderStagedRun(out.staging(), video->path(), o.video.Arguments());
    fmt::print("  video {}: rendered\n", o.video_path);
  }
#endif
  if (video) video->Check();  // both outputs checked before either is put in place
  out.Commit();
  if (video) video->Commit();
  fmt::print("  wrote {}{}\n", out_dir.string(), video ? " and " + o.video_path : "");
  return ExitCodeOf({result.status});
}

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd =
      app.add_subcommand("run",
                         "Fly one scene and write DIR/log.csv, summary.json (how it ended, "
                         "provenance), scene.toml (the resolved scene) and schedule.csv");
  cmd->add_option("scene", opts->scene_path, "Scene file (TOML), e.g. scenes/run11.toml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option(
      "--out", opts->out_dir,
      "Output directory: new, empty, or written by vtolsim (default: runs/<scene name>)");
  cmd->add_option("--log-every", opts->log_every, "Log every N-th step (the last always)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-plots", opts->no_plots,
                "Skip the plots (DIR/altitude, vx, vz, approach, history .png/.svg; they need "
                "gnuplot)");
#ifdef VTOL_HAVE_RENDER
  CLI::Option* video = cmd->add_option(
      "--video", opts->video_path,
      "Also render the approach to this MP4 (OSMesa + ffmpeg), with the options of vtolsim "
      "render below (each needs --video)");
  opts->video.AddTo(cmd, video);
#endif
  opts->overrides.AddTo(cmd);
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Run(*opts); }); });
}

}  // namespace vtol::cli
