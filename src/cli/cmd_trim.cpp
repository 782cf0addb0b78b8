// vtolsim trim: the equilibrium of the Appendix A analytic model beside the trim of Tables
// B-II..B-IV, at one condition or at every row of Table A-I.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "aero/analytic.h"
#include "aero/analytic_table_a1.h"
#include "aero/analytic_tables.h"
#include "aero/analytic_trim.h"
#include "base/input_error.h"
#include "base/units.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/vehicle_file.h"

namespace vtol::cli {
namespace {

constexpr double kMaxKts = 160.0;
constexpr double kMaxClimbFpm = 3000.0;

struct TrimOptions {
  std::optional<double> kts;
  double fpm = 0;
  bool fpm_given = false;
  std::optional<double> vx_mps;  // the condition in the scenes' units, for --kts and --fpm
  std::optional<double> vz_mps;  // positive descending, as a scene's V_z
  bool si = false;               // print in the scenes' units
  bool table_a1 = false;
  std::string json_path;
  std::string inflow = "exact";
  std::string equations = "full";
  std::string mu = "flight-speed";
  std::string alpha0_speed = "horizontal";
  std::optional<double> disk_area_ft2;
  DataOption data;
  OutputOptions output;
};

struct Setup {
  aero::AnalyticConstants constants;
  aero::AnalyticVariant variant;
};

Setup MakeSetup(const TrimOptions& o) {
  Setup s;
  s.variant.inflow = o.inflow == "approx" ? aero::InflowModel::kApprox : aero::InflowModel::kExact;
  if (o.equations == "small-angle") s.variant.equations = aero::PathEquations::kSmallAngle;
  if (o.equations == "small-angle-printed") {
    s.variant.equations = aero::PathEquations::kSmallAngleAsPrinted;
  }
  if (o.mu == "disk-plane") s.variant.advance_ratio = aero::AdvanceRatio::kDiskPlane;
  if (o.alpha0_speed == "airspeed") s.variant.alpha0_speed = aero::Alpha0Speed::kAirspeed;
  if (o.disk_area_ft2) s.constants.disk_area_ft2 = *o.disk_area_ft2;
  return s;
}

nlohmann::json VariantJson(const TrimOptions& o, const Setup& s) {
  return {{"inflow", o.inflow},
          {"equations", o.equations},
          {"mu", o.mu},
          {"alpha0_speed", o.alpha0_speed},
          {"disk_area_ft2", s.constants.disk_area_ft2}};
}

std::string VariantLine(const TrimOptions& o, const Setup& s) {
  return fmt::format(
      "analytic variant: inflow {} ({}), equations {}, mu {}, alpha_0 by {} speed, S = {:g} ft^2",
      o.inflow, o.inflow == "exact" ? "eq. A-10" : "eqs. A-11/A-12",
      o.equations == "full" ? "A-1/A-2" : o.equations + " A-6/A-7", o.mu, o.alpha0_speed,
      s.constants.disk_area_ft2);
}

double Deg(double rad) {
  return rad * units::kDegPerRad;
}

// The condition in the scenes' units and sign (docs/SCENES.md): V_x in m/s, V_z in m/s
// positive descending, where the report's climb rate in ft/min is positive climbing.
double VxMps(double kts) {
  return kts * units::kMpsPerKnot;
}
double VzMps(double climb_fpm) {
  return -climb_fpm * units::kMpsPerFpm + 0.0;  // + 0.0: level flight is 0, not -0 ("-0.00")
}

// A control as printed: inches (the report's Tables A-I, B-II..B-IV) or, with --si, cm (the
// scenes', the log's dc_cm and de_cm, the FCS gains of Figure 4).
struct ControlUnit {
  double per_in = 1.0;
  const char* name = "in";
};
ControlUnit ControlUnitOf(const TrimOptions& o) {
  return o.si ? ControlUnit{units::kCmPerInch, "cm"} : ControlUnit{};
}

nlohmann::json AnalyticJson(const aero::AnalyticTrim& t) {
  nlohmann::json j = {{"status", aero::ToString(t.status)}, {"reason", t.reason}};
  if (t.status == aero::AnalyticTrimStatus::kNoTrim ||
      t.status == aero::AnalyticTrimStatus::kNoInflow) {
    for (const char* key : {"dc_in", "alpha_deg", "theta_deg"}) j[key] = nullptr;
    return j;
  }
  const aero::AnalyticForces& f = t.forces;
  j.update({{"dc_in", t.dc_in},
            {"dc_cm", t.dc_in * units::kCmPerInch},
            {"alpha_deg", Deg(t.alpha_rad)},
            {"theta_deg", Deg(t.theta_rad)},
            {"alpha0_deg", Deg(t.alpha0_rad)},
            {"alpha_nfp_deg", Deg(t.alpha_nfp_rad)},
            {"thrust_lb", f.thrust_lb},
            {"h_lb", f.h_lb},
            {"h0_lb", f.h_profile_lb},
            {"hi_lb", f.h_induced_lb},
            {"dp_lb", f.parasite_lb},
            {"ct", f.ct},
            {"mu", f.mu},
            {"lambda", f.lambda},
            {"theta0_deg", Deg(f.theta0_rad)},
            {"inflow_roots", f.inflow_roots},
            {"iterations", t.iterations},
            {"residual_vdot_fps2", t.residual.v_dot_fps2},
            {"residual_v_gammadot_fps2", t.residual.v_gamma_dot_fps2}});
  return j;
}

nlohmann::json TablesJson(const aero::TableTrimInReportUnits& t) {
  return {{"dc_in", t.dc_in},
          {"dc_cm", t.dc_in * units::kCmPerInch},
          {"theta_deg", t.theta_deg},
          {"alpha_deg", t.alpha_deg},
          {"gamma_deg", t.gamma_deg},
          {"de_in", t.de_in},
          {"de_cm", t.de_in * units::kCmPerInch},
          {"outside", t.outside}};
}

bool HasValues(const aero::AnalyticTrim& t) {
  return t.status == aero::AnalyticTrimStatus::kConverged ||
         t.status == aero::AnalyticTrimStatus::kOutsideCollectiveTravel;
}

int TrimOne(const TrimOptions& o, const Setup& s, const tables::TrimTable& table, JsonFile& json) {
  const double kts = *o.kts;
  const aero::AnalyticTrim a = aero::SolveAnalyticTrim(s.constants, s.variant, kts, o.fpm);
  const aero::TableTrimInReportUnits t = aero::LookupTableTrim(table, kts, o.fpm);

  fmt::print("Trim of the YHC-1A at {:g} kts horizontal, climb {:+g} ft/min ", kts, o.fpm);
  fmt::print("(V = {:.2f} kts, flight path {:+.2f} deg), 13,400 lb, sea level\n",
             a.v_fps / aero::kFpsPerKnot, Deg(a.gamma_rad));
  if (o.si) {
    fmt::print("in the scenes' units: V_x {:.3f} m/s, V_z {:+.3f} m/s (positive descending)\n",
               VxMps(kts), VzMps(o.fpm));
  }
  fmt::print("\n");
  const ControlUnit unit = ControlUnitOf(o);
  fmt::print("{:<30} {:>12} {:>14} {:>12}\n", "", "analytic", "tables", "analytic -");
  fmt::print("{:<30} {:>12} {:>14} {:>12}\n", "", "(App. A)", "(B-II..B-IV)", "tables");
  auto row = [&](const std::string& name, double ours, double theirs) {
    if (HasValues(a)) {
      fmt::print("{:<30} {:>12.3f} {:>14.3f} {:>+12.3f}\n", name, ours, theirs, ours - theirs);
    } else {
      fmt::print("{:<30} {:>12} {:>14.3f} {:>12}\n", name, "-", theirs, "-");
    }
  };
  row(fmt::format("collective dc [{}]", unit.name), a.dc_in * unit.per_in, t.dc_in * unit.per_in);
  row("angle of attack alpha [deg]", Deg(a.alpha_rad), t.alpha_deg);
  row("pitch attitude theta [deg]", Deg(a.theta_rad), t.theta_deg);
  fmt::print("{:<30} {:>12} {:>14.3f}\n", fmt::format("longitudinal stick de [{}]", unit.name), "-",
             t.de_in * unit.per_in);
  fmt::print("\nanalytic: {}", aero::ToString(a.status));
  if (!a.reason.empty()) fmt::print(": {}", a.reason);
  fmt::print("\n");
  if (HasValues(a)) {
    const aero::AnalyticForces& f = a.forces;
    fmt::print(
        "  alpha_0 {:.2f} deg, alpha - alpha_0 {:+.3f} deg; T {:.0f} lb, H {:.0f} lb (H_0 {:.0f}, "
        "H_i {:.0f}), D_p {:.0f} lb\n  C_T {:.5f}, mu {:.4f}, lambda {:+.5f}, theta_0 {:.3f} deg; "
        "{} Newton iterations, residuals {:.1e} / {:.1e} ft/s^2\n",
        Deg(a.alpha0_rad), Deg(a.alpha_nfp_rad), f.thrust_lb, f.h_lb, f.h_profile_lb,
        f.h_induced_lb, f.parasite_lb, f.ct, f.mu, f.lambda, Deg(f.theta0_rad), a.iterations,
        a.residual.v_dot_fps2, a.residual.v_gamma_dot_fps2);
  }
  if (t.outside) fmt::print("tables: outside their grid, clamped at the edge\n");
  fmt::print("{}\n", VariantLine(o, s));

  json.Write({{"condition",
               {{"v_horizontal_kts", kts},
                {"climb_fpm", o.fpm},
                {"vx_mps", VxMps(kts)},
                {"vz_mps", VzMps(o.fpm)},
                {"v_kts", a.v_fps / aero::kFpsPerKnot},
                {"gamma_deg", Deg(a.gamma_rad)}}},
              {"variant", VariantJson(o, s)},
              {"analytic", AnalyticJson(a)},
              {"tables", TablesJson(t)}});
  return a.ok() ? kExitOk : kExitFailure;
}

int TrimTableA1(const TrimOptions& o, const Setup& s, const tables::TrimTable& table,
                JsonFile& json) {
  const ControlUnit unit = ControlUnitOf(o);
  const double k = unit.per_in;
  fmt::print(
      "TR-64 Table A-I: trim collective dc [{}] and angle of attack alpha [deg], 13,400 lb, "
      "sea level\n(1) Boeing-Vertol, (2) the report's Appendix A, ours = Appendix A here, "
      "tables = B-II..B-IV\n\n",
      unit.name);
  // The condition: the report's horizontal speed and climb rate, or the scenes' V_x and V_z.
  const auto condition = [&](double kts, double fpm) {
    return o.si ? fmt::format("{:>5.2f} {:>+6.2f}", VxMps(kts), VzMps(fpm))
                : fmt::format("{:>4g} {:>+6g}", kts, fpm);
  };
  const int w = o.si ? 5 : 4;
  fmt::print(
      "{:>{}} {:>6} | {:>5} {:>5} {:>6} {:>6} {:>7} {:>7} | {:>6} {:>6} {:>7} {:>7} "
      "{:>7} {:>7}\n",
      o.si ? "V_x" : "V_h", w, o.si ? "V_z" : "climb", "dc(1)", "dc(2)", "ours", "tables", "ours-2",
      "ours-1", "al(1)", "al(2)", "ours", "tables", "ours-2", "ours-1");
  fmt::print("{:>{}} {:>6} |{}\n", o.si ? "m/s" : "kts", w, o.si ? "m/s" : "fpm",
             o.si ? " (V_z positive descending; dc in cm)" : "");
  nlohmann::json rows = nlohmann::json::array();
  double max_ddc = 0, max_dalpha = 0;
  bool all_ok = true;
  for (const aero::TableA1Row& r : aero::kTableA1) {
    const aero::AnalyticTrim a =
        aero::SolveAnalyticTrim(s.constants, s.variant, r.v_horizontal_kts, r.climb_fpm);
    const aero::TableTrimInReportUnits t =
        aero::LookupTableTrim(table, r.v_horizontal_kts, r.climb_fpm);
    nlohmann::json j = {{"v_horizontal_kts", r.v_horizontal_kts},
                        {"climb_fpm", r.climb_fpm},
                        {"vx_mps", VxMps(r.v_horizontal_kts)},
                        {"vz_mps", VzMps(r.climb_fpm)},
                        {"dc_vertol_in", r.dc_vertol_in},
                        {"dc_report_in", r.dc_report_in},
                        {"alpha_vertol_deg", r.alpha_vertol_deg},
                        {"alpha_report_deg", r.alpha_report_deg},
                        {"analytic", AnalyticJson(a)},
                        {"tables", TablesJson(t)}};
    rows.push_back(j);
    if (!a.ok()) {
      all_ok = false;
      fmt::print("{} | {:>5.2f} {:>5.2f}  ({}: {})\n", condition(r.v_horizontal_kts, r.climb_fpm),
                 r.dc_vertol_in * k, r.dc_report_in * k, aero::ToString(a.status), a.reason);
      continue;
    }
    const double alpha_deg = Deg(a.alpha_rad);
    max_ddc = std::max(max_ddc, std::abs(a.dc_in - r.dc_report_in));
    max_dalpha = std::max(max_dalpha, std::abs(alpha_deg - r.alpha_report_deg));
    fmt::print(
        "{} | {:>5.2f} {:>5.2f} {:>6.2f} {:>6.2f} {:>+7.2f} {:>+7.2f} | {:>6.2f} "
        "{:>6.2f} {:>7.2f} {:>7.2f} {:>+7.2f} {:>+7.2f}\n",
        condition(r.v_horizontal_kts, r.climb_fpm), r.dc_vertol_in * k, r.dc_report_in * k,
        a.dc_in * k, t.dc_in * k, (a.dc_in - r.dc_report_in) * k, (a.dc_in - r.dc_vertol_in) * k,
        r.alpha_vertol_deg, r.alpha_report_deg, alpha_deg, t.alpha_deg,
        alpha_deg - r.alpha_report_deg, alpha_deg - r.alpha_vertol_deg);
  }
  fmt::print("\nlargest |ours - (2)|: dc {:.2f} {}, alpha {:.2f} deg\n", max_ddc * k, unit.name,
             max_dalpha);
  fmt::print("{}\n", VariantLine(o, s));
  json.Write({{"variant", VariantJson(o, s)},
              {"rows", rows},
              {"max_abs_diff_report", {{"dc_in", max_ddc}, {"alpha_deg", max_dalpha}}}});
  return all_ok ? kExitOk : kExitFailure;
}

// --vx and --vz as the report's --kts and --fpm, which the solvers and Table A-I take.
TrimOptions InReportUnits(TrimOptions o) {
  if (o.vx_mps) o.kts = *o.vx_mps / units::kMpsPerKnot;
  if (o.vz_mps) o.fpm = -*o.vz_mps / units::kMpsPerFpm;
  return o;
}

int Trim(const TrimOptions& given) {
  if ((given.kts || given.fpm_given) && (given.vx_mps || given.vz_mps)) {
    throw InputError(
        "give the condition in the report's units (--kts, --fpm) or in the scenes' (--vx, "
        "--vz), not both");
  }
  const TrimOptions o = InReportUnits(given);
  if (o.table_a1 == o.kts.has_value()) {
    throw InputError("give either --kts (with --fpm), --vx (with --vz) or --table-a1");
  }
  if (o.kts && !(*o.kts >= 0.0 && *o.kts <= kMaxKts)) {
    throw InputError(given.vx_mps ? fmt::format("--vx {:g}: the horizontal speed must be 0 to "
                                                "{:.2f} m/s ({:g} kts)",
                                                *given.vx_mps, VxMps(kMaxKts), kMaxKts)
                                  : fmt::format("--kts {:g}: the horizontal speed must be 0 to "
                                                "{:g} kts",
                                                *o.kts, kMaxKts));
  }
  if (!(std::abs(o.fpm) <= kMaxClimbFpm)) {
    throw InputError(given.vz_mps ? fmt::format("--vz {:g}: the rate of descent must be within "
                                                "+-{:.2f} m/s ({:g} ft/min)",
                                                *given.vz_mps, -VzMps(kMaxClimbFpm), kMaxClimbFpm)
                                  : fmt::format("--fpm {:g}: the climb rate must be within "
                                                "+-{:g} ft/min",
                                                o.fpm, kMaxClimbFpm));
  }
  if (o.disk_area_ft2 && !(*o.disk_area_ft2 > 0.0)) {
    throw InputError("--disk-area must be positive");
  }
  JsonFile json(o.json_path, o.output.policy());
  const Setup s = MakeSetup(o);
  const sim::SimModel model = io::LoadDefaultModel(o.data.Resolve());
  return o.table_a1 ? TrimTableA1(o, s, model.trim, json) : TrimOne(o, s, model.trim, json);
}

}  // namespace

void AddTrimCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<TrimOptions>();
  CLI::App* cmd = app.add_subcommand(
      "trim",
      "Trim (equilibrium) collective and angle of attack of the Appendix A analytic model, "
      "beside the trim of Tables B-II..B-IV");
  cmd->footer(
      "Examples:\n  vtolsim trim --kts 40 --fpm 0\n  vtolsim trim --kts 80 --fpm -1500 --json "
      "t.json\n  vtolsim trim --vx 25 --vz 2.5 --si   (25 m/s, descending 2.5 m/s; dc, de in "
      "cm)\n  vtolsim trim --table-a1\n  vtolsim trim --table-a1 --inflow approx "
      "--equations small-angle\nExit code 1 if the analytic model has no trim there, 2 on bad "
      "options.");
  cmd->add_option("--kts", opts->kts, "Horizontal speed [kts], 0 to 160");
  CLI::Option* fpm =
      cmd->add_option("--fpm", opts->fpm,
                      "Climb rate [ft/min], positive climbing (the tables' rate of descent is its "
                      "negative), within +-3000; default 0");
  cmd->add_option("--vx", opts->vx_mps,
                  "Instead of --kts: the horizontal speed in the scenes' units [m/s], 0 to 82.31");
  cmd->add_option("--vz", opts->vz_mps,
                  "Instead of --fpm: the vertical speed in the scenes' units and sign [m/s], "
                  "positive descending (a scene's V_z), within +-15.24; default 0");
  cmd->add_flag("--si", opts->si,
                "Print in the scenes' units: the condition as V_x, V_z [m/s] (V_z positive "
                "descending), the controls dc, de in cm (as the log's dc_cm, de_cm); the JSON "
                "has both units always");
  cmd->add_flag("--table-a1", opts->table_a1,
                "Every row of TR-64 Table A-I: Vertol's column (1), the report's (2), ours, "
                "the tables', and the differences");
  cmd->add_option("--json", opts->json_path, "Also write the result as JSON to FILE")
      ->type_name("FILE");
  cmd->add_option("--inflow", opts->inflow,
                  "Inflow: 'exact' (eq. A-10 solved, default) or 'approx' (eqs. A-11/A-12)")
      ->check(CLI::IsMember({"exact", "approx"}));
  cmd->add_option("--equations", opts->equations,
                  "Equations of motion: 'full' (A-1/A-2, default), 'small-angle' (A-6/A-7 with "
                  "mg cos gamma) or 'small-angle-printed' (A-7's misprinted mg cos(alpha - "
                  "alpha_0))")
      ->check(CLI::IsMember({"full", "small-angle", "small-angle-printed"}));
  cmd->add_option("--mu", opts->mu,
                  "Advance ratio (eq. A-9): 'flight-speed' (V / Omega R, default) or "
                  "'disk-plane' (V cos(alpha - alpha_0) / Omega R)")
      ->check(CLI::IsMember({"flight-speed", "disk-plane"}));
  cmd->add_option("--alpha0-speed", opts->alpha0_speed,
                  "Speed that switches alpha_0 from 9 to 11.25 deg above 80 kts: 'horizontal' "
                  "(default) or 'airspeed'")
      ->check(CLI::IsMember({"horizontal", "airspeed"}));
  cmd->add_option("--disk-area", opts->disk_area_ft2,
                  "Override S, the rotors' disk area [ft^2] (default 3670 of Table B-I; "
                  "Appendix A's printed 367 is a typo)");
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, fpm, exit_code] {
    opts->fpm_given = fpm->count() > 0;
    *exit_code = Guarded([&] { return Trim(*opts); });
  });
}

}  // namespace vtol::cli
