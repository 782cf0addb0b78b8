// vtolsim linearize: the bare airframe's and the closed loops' linear models about a trim
// point, their modes, and the margins of the V_x and V_z loops (docs/LINEARIZE.md).
#include <fmt/core.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "analysis/linearization.h"
#include "analysis/linearization_json.h"
#include "base/checked_file.h"
#include "base/input_error.h"
#include "base/units.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "plot/gnuplot_process.h"
#include "plot/linearize_plots.h"
#include "sim/guidance_setup.h"

namespace vtol::cli {
namespace {

using analysis::Mode;

struct LinearizeOptions {
  std::string scene_path;
  std::vector<std::string> settings;
  std::optional<double> kts;
  std::optional<double> fpm;
  std::optional<double> at_x_m;
  int stations = 30;
  std::string out_dir;
  std::string json_path;
  bool no_plots = false;
  DataOption data;
  OutputOptions output;
};

// The operating point the options ask for (the approach's start by default).
analysis::OperatingPoint ChoosePoint(const LinearizeOptions& o, const sim::SimModel& model,
                                     const guidance::GuidanceModel& approach) {
  const guidance::GuidanceSchedule& schedule = approach.approach;
  if (o.kts && o.at_x_m) throw InputError("give either --kts (with --fpm) or --at-x, not both");
  if (o.fpm && !o.kts) throw InputError("--fpm needs --kts");
  if (!o.kts) {
    const double x = o.at_x_m.value_or(schedule.first_x_m());
    if (!(x >= schedule.first_x_m() && x <= schedule.last_x_m())) {
      throw InputError(fmt::format("--at-x {:g}: outside the approach's schedule, {:g} to {:g} m",
                                   x, schedule.first_x_m(), schedule.last_x_m()));
    }
    return analysis::NominalAt(model, approach, x);
  }
  const std::vector<double>& speeds = model.trim.speeds_mps();
  const std::vector<double>& descents = model.trim.descent_rates_mps();
  const double vx = *o.kts * units::kMpsPerKnot;
  const double vz = 0.0 - o.fpm.value_or(0) * units::kMpsPerFpm;  // --fpm climbs, as in `trim`
  if (!(vx >= speeds.front() && vx <= speeds.back())) {
    throw InputError(fmt::format("--kts {:g}: outside the tables' speeds, {:g} to {:g} kts", *o.kts,
                                 speeds.front() / units::kMpsPerKnot,
                                 speeds.back() / units::kMpsPerKnot));
  }
  if (!(vz >= descents.front() && vz <= descents.back())) {
    throw InputError(fmt::format(
        "--fpm {:g}: outside the tables' rates of climb, {:+.0f} to {:+.0f} ft/min", *o.fpm,
        -descents.back() / units::kMpsPerFpm, -descents.front() / units::kMpsPerFpm));
  }
  // The position enters nothing with the guidance held: the approach's start.
  const guidance::GuidancePoint start = schedule.At(schedule.first_x_m());
  return analysis::TrimAt(model, start.x_m, start.zn_m, vx, vz);
}

std::string ImaginaryPart(const Mode& m) {
  return m.oscillatory() ? fmt::format("±{:.5f}", m.eigenvalue.imag()) : "";
}

// The period of an oscillation, the time constant of a subsidence (negative: of a divergence).
std::string TimeScale(const Mode& m) {
  if (m.wn_radps == 0 || !std::isfinite(m.zeta)) return "-";
  if (m.oscillatory())
    return fmt::format("period {:.2f} s", 2 * std::numbers::pi / m.eigenvalue.imag());
  return fmt::format("tau {:+.2f} s", -1 / m.eigenvalue.real());
}

void PrintModes(const std::string& title, const analysis::LinearSystem& s) {
  std::string states;
  for (analysis::StateVar v : s.model.states) {
    states += (states.empty() ? "" : ", ") + std::string(analysis::Info(v).symbol);
  }
  fmt::print("\n{} (states {}):\n", title, states);
  fmt::print("  {:<40} {:>10} {:>11} {:>10} {:>7}\n", "mode", "re [1/s]", "im [rad/s]",
             "wn [rad/s]", "zeta");
  for (const Mode& m : s.modes) {
    fmt::print("  {:<40} {:>+10.5f} {:>11} {:>10.4f} {:>7}  {}\n", m.name, m.eigenvalue.real(),
               ImaginaryPart(m), m.wn_radps,
               std::isfinite(m.zeta) ? fmt::format("{:+.3f}", m.zeta) : "-", TimeScale(m));
  }
}

void PrintMatrix(const std::string& name, const Eigen::MatrixXd& m,
                 const std::vector<analysis::StateVar>& rows) {
  fmt::print("  {}:\n", name);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    fmt::print("    d{:<6}/dt", analysis::Info(rows[static_cast<std::size_t>(i)]).symbol);
    for (Eigen::Index j = 0; j < m.cols(); ++j) fmt::print(" {:>+11.5f}", m(i, j));
    fmt::print("\n");
  }
}

void PrintLoop(const char* name, const analysis::LoopAnalysis& loop) {
  const analysis::LoopMargins& m = loop.margins;
  const auto gm = m.gain_margin();
  const auto pm = m.phase_margin();
  const int unstable = m.unstable_open_loop_poles;
  fmt::print("  {} loop broken at {}: gain margin {}, phase margin {}{}\n", name,
             analysis::Info(loop.broken_at).symbol,
             gm ? fmt::format("{:+.2f} dB{} at {:.3f} rad/s", gm->margin,
                              gm->margin < 0 ? " (a gain reduction)" : "", gm->w_radps)
                : "unbounded (no phase crossover)",
             pm ? fmt::format("{:+.1f} deg at {:.3f} rad/s", pm->margin, pm->w_radps)
                : "unbounded (no gain crossover)",
             unstable ? fmt::format("; the open loop has {} unstable pole{}", unstable,
                                    unstable > 1 ? "s" : "")
                      : "");
}

void PrintLinearization(const sim::SceneDef& scene, const analysis::Linearization& lin) {
  const analysis::OperatingPoint& p = lin.point;
  const tables::TrimPoint& t = p.trim.trim;
  fmt::print(
      "Linearization of the YHC-1A about trim at V_x {:.2f} m/s ({:.1f} kts), V_z {:+.2f} "
      "m/s ({:+.0f} ft/min, positive descending)",
      p.kin.vx_mps, p.kin.vx_mps / units::kMpsPerKnot, p.kin.vz_mps,
      p.kin.vz_mps / units::kMpsPerFpm);
  if (p.nominal_x_m) {
    fmt::print(",\non the nominal of {} at x = {:.1f} m, h = {:.1f} m", scene.name, p.kin.x_m,
               -p.kin.z_m);
  }
  fmt::print(
      "\ntrim (Tables B-II..B-IV): theta_o {:.3f} deg, de_o {:.3f} cm, dc_o {:.3f} cm; "
      "mass {:.0f} kg{}\n",
      t.theta_o_rad * units::kDegPerRad, t.de_o_cm, t.dc_o_cm, p.state.mass_kg,
      p.trim.outside ? " (outside the tables' grid: clamped)" : "");
  if (p.on_speed_breakpoint || p.on_descent_breakpoint) {
    fmt::print(
        "on a breakpoint of the tables' {}: the trim values' slopes differ on either "
        "side, and the matrices take their mean (docs/MODEL.md)\n",
        p.on_speed_breakpoint && p.on_descent_breakpoint ? "speeds and rates of descent"
        : p.on_speed_breakpoint                          ? "speeds"
                                                         : "rates of descent");
  }
  PrintModes("Bare airframe, controls held at trim", lin.airframe);
  PrintMatrix("A (columns as the states, SI)", lin.airframe.model.a, lin.airframe.model.states);
  PrintMatrix("B (columns δe, δc, per cm)", lin.airframe.model.b, lin.airframe.model.states);
  PrintModes("Airframe + FCS, eqs. (27)-(32), guidance commands held", lin.fcs_loop);
  if (lin.guidance_loop) {
    PrintModes("Airframe + FCS + guidance, eqs. (16)-(17)", *lin.guidance_loop);
  }
  fmt::print(
      "\nLoop margins (one loop broken at its control, the other closed, guidance "
      "held):\n");
  PrintLoop("V_x", lin.vx_loop);
  PrintLoop("V_z", lin.vz_loop);
}

int Linearize(const LinearizeOptions& o) {
  std::vector<std::string> left_out;
  const sim::SceneDef scene = analysis::StillAirScene(
      o.scene_path.empty() ? io::ParseScene("", "the default scene", o.settings)
                           : io::LoadScene(o.scene_path, o.settings),
      &left_out);
  for (const std::string& what : left_out) {
    fmt::print(stderr, "vtolsim: note: linearize leaves out {}\n", what);
  }
  const sim::SimModel model = io::LoadSceneModel(o.data.Resolve(), scene);
  const guidance::GuidanceModel approach = sim::BuildGuidance(model, scene);
  const analysis::OperatingPoint point = ChoosePoint(o, model, approach);
  // Every output is checked before the work.
  const bool plots = !o.out_dir.empty() && !o.no_plots;
  if (plots) plot::CheckGnuplot({});
  std::optional<base::OutputSet> out;
  if (!o.out_dir.empty()) {
    out.emplace(o.out_dir, "linearize", base::Placement::kOwnDirectory, o.output.policy());
    out->Stage("linearization.json");
  }
  std::optional<FileTarget> json;
  if (!o.json_path.empty()) json.emplace(o.json_path, out ? &*out : nullptr, o.output.policy());

  const analysis::Linearization lin = analysis::LinearizeFlight(model, scene, approach, point);
  const std::vector<analysis::Station> stations =
      analysis::LinearizeAlongApproach(model, scene, approach, o.stations);
  PrintLinearization(scene, lin);

  const std::string text = analysis::LinearizationJson(lin, stations).dump(2) + "\n";
  if (out) {
    base::WriteWholeFile(out->staging() / "linearization.json", text);
    if (plots) plot::WriteLinearizationPlots(out->staging(), lin, stations);
  }
  if (json) {
    base::WriteWholeFile(json->path(), text);
    json->Check();
  }
  if (out) {
    out->Commit();
    fmt::print("\nwrote {}\n", o.out_dir);
  }
  if (json) {
    json->Commit();
    fmt::print("wrote {}\n", o.json_path);
  }
  return kExitOk;
}

}  // namespace

void AddLinearizeCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<LinearizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "linearize",
      "Linear models about a trim point, as numerical Jacobians of the simulation's own rates: "
      "the bare airframe, the airframe with the FCS, and with the guidance on the nominal; "
      "their modes (frequency, damping) and the V_x and V_z loops' gain and phase margins");
  cmd->footer(
      "The point: --kts with --fpm (a trim of the tables), or --at-x (the scene's nominal at "
      "that range, where the guidance loop is linearized too); by default the nominal at the "
      "approach's start. The scene's wind, gusts, turbulence and sensor errors are left out.\n"
      "Examples:\n  vtolsim linearize\n  vtolsim linearize --kts 40 --fpm -1000\n"
      "  vtolsim linearize scenes/run10-nominal.toml --at-x -1500 --out lin/\n"
      "With --out DIR: linearization.json, bode_vx, bode_vz and root_locus (.png, .svg).");
  cmd->add_option("scene", opts->scene_path,
                  "Scene file (TOML) whose nominal and options are linearized (default: the "
                  "report's approach)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", opts->settings,
                  "Override a scene key, KEY=VALUE (as `run --set`), e.g. --set "
                  "nominal.cruise_vx_mps=18")
      ->allow_extra_args(false);
  cmd->add_option("--kts", opts->kts, "Trim at this horizontal speed [kts] of the tables");
  cmd->add_option("--fpm", opts->fpm,
                  "... and this climb rate [ft/min], positive climbing as in `vtolsim trim` "
                  "(the tables' rate of descent is its negative); default 0");
  cmd->add_option("--at-x", opts->at_x_m,
                  "Linearize on the scene's nominal at this range [m] (its approach schedule's "
                  "first to last range)");
  cmd->add_option("--stations", opts->stations,
                  "Ranges along the approach at which the closed loops' modes are computed "
                  "(JSON, root-locus plot)")
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--out", opts->out_dir,
                  "Write DIR/linearization.json and the plots (new, empty, or written by "
                  "vtolsim)");
  cmd->add_option("--json", opts->json_path, "Also write the JSON to FILE")->type_name("FILE");
  cmd->add_flag("--no-plots", opts->no_plots, "With --out: skip the plots (they need gnuplot)");
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Linearize(*opts); }); });
}

}  // namespace vtol::cli
