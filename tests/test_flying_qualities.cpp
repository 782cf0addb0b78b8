// Flying qualities and the tables' envelope: the default landing flies near trim (its
// summary's figures against the limits docs/MODEL.md argues), the figures are the plant's
// (a point mass flies the nominal's accelerations exactly), nothing before start-flare
// depends on the terminal phases, and a run that leaves Tables B-II..B-IV says where, as its
// log has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/log_schema.h"
#include "base/units.h"
#include "guidance/nominal_trajectory.h"
#include "helpers.h"
#include "io/run_outputs.h"
#include "io/scene_file.h"
#include "sim/batch.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

using units::kDegPerRad;

// The summary's figures of one phase (or of "airborne").
const nlohmann::json& PhaseFigures(const nlohmann::json& summary, const std::string& phase) {
  const nlohmann::json& fq = summary.at("flying_qualities");
  if (phase == "airborne") return fq.at("airborne");
  for (const nlohmann::json& p : fq.at("phases")) {
    if (p.at("phase") == phase) return p;
  }
  ADD_FAILURE() << "no phase " << phase;
  return fq.at("airborne");
}

// The extremes of Tables B-II..B-IV's trim attitude, in degrees.
std::pair<double, double> TrimAttitudeRange() {
  const tables::TrimTable& t = Model().trim;
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < t.speeds_mps().size(); ++i) {
    for (std::size_t j = 0; j < t.descent_rates_mps().size(); ++j) {
      lo = std::min(lo, t.At(i, j).theta_o_rad * kDegPerRad);
      hi = std::max(hi, t.At(i, j).theta_o_rad * kDegPerRad);
    }
  }
  return {lo, hi};
}

TEST(FlyingQualities, TheDefaultLandingFlaresNearTrimAndHoldsItsSpeed) {
  const sim::SceneDef scene = LoadSceneNamed("landing.toml");
  const sim::RunResult r = sim::RunScene(Model(), scene);
  ASSERT_EQ(r.status, sim::RunStatus::kLanded) << r.reason;
  EXPECT_LT(std::abs(r.touchdown->x_m), 2.0);
  const nlohmann::json summary = io::MakeSummary(scene, r);
  const nlohmann::json& flight = PhaseFigures(summary, "airborne");
  // "In the vicinity of trim" (TR-64): no state further than 6 degrees from the trim
  // attitude of its own velocity (the flare's 0.8 m/s^2 deceleration alone takes 4.7), and
  // the attitude within the tables' range of trim attitudes widened by 5 degrees.
  EXPECT_LE(flight.at("theta_off_trim_max_deg").get<double>(), 6.0);
  const auto [trim_lo_deg, trim_hi_deg] = TrimAttitudeRange();
  EXPECT_LE(flight.at("theta_max_deg").get<double>(), trim_hi_deg + 5.0);
  EXPECT_GE(flight.at("theta_min_deg").get<double>(), trim_lo_deg - 5.0);
  // Smooth: the deceleration the guidance asks for not overdriven by more than half, and
  // the attitude changing at under 2 degrees/s (its 4.7 degrees are ramped over 5 s).
  EXPECT_LE(flight.at("ax_max_mps2").get<double>(), 1.5 * scene.nominal.flare_decel_mps2);
  EXPECT_LE(flight.at("q_max_dps").get<double>(), 2.0);
  // V_x comes down to the hold speed without undershooting it by more than 0.5 m/s, and
  // holds it within that.
  const double hold = scene.nominal.hold_vx_mps;
  bool flared = false;
  for (const sim::LogRow& row : r.log) {
    const std::string phase = row.phase;
    flared = flared || phase == "flare";
    if (!flared || phase == "final-deceleration") continue;
    if (phase == "hover") break;
    EXPECT_GE(row.vx_mps, hold - 0.5) << phase << " at t = " << row.t_s;
    if (phase == "hold") {
      EXPECT_LE(row.vx_mps, hold + 0.5) << "t = " << row.t_s;
    }
  }
  EXPECT_TRUE(flared);
}

// The figures from every logged step, as flying_qualities.h defines them: accelerations
// the change of velocity over a step, the jerk their change between steps, each the phase
// of the state the step ends in.
TEST(FlyingQualities, TheFiguresAreThoseOfEveryStepNotOfTheWrittenLog) {
  const sim::RunResult r = sim::RunScene(Model(), LoadSceneNamed("landing.toml"));
  const double dt = 0.01;
  for (const sim::PhaseQualities& p : r.flying_qualities.phases) {
    double theta_max = -1e9, q_max = 0, ax_max = 0, jerk_max = 0;
    for (std::size_t i = 0; i < r.log.size(); ++i) {
      if (p.phase != r.log[i].phase) continue;
      theta_max = std::max(theta_max, r.log[i].theta_deg);
      q_max = std::max(q_max, std::abs(r.log[i].q_dps));
      if (i == 0) continue;
      const double ax = (r.log[i].vx_mps - r.log[i - 1].vx_mps) / dt;
      ax_max = std::max(ax_max, std::abs(ax));
      if (i == 1) continue;
      const double ax_before = (r.log[i - 1].vx_mps - r.log[i - 2].vx_mps) / dt;
      const double az = (r.log[i].vz_mps - r.log[i - 1].vz_mps) / dt;
      const double az_before = (r.log[i - 1].vz_mps - r.log[i - 2].vz_mps) / dt;
      jerk_max = std::max(jerk_max, std::hypot(ax - ax_before, az - az_before) / dt);
    }
    EXPECT_EQ(p.theta_max_deg, theta_max) << p.phase;
    EXPECT_EQ(p.q_max_dps, q_max) << p.phase;
    EXPECT_NEAR(p.ax_max_mps2, ax_max, 1e-9 * std::max(1.0, ax_max)) << p.phase;
    EXPECT_NEAR(p.jerk_max_mps3, jerk_max, 1e-9 * std::max(1.0, jerk_max)) << p.phase;
  }
  // --log-every thins the file, not the figures.
  TempDir tmp;
  const auto cli = RunVtolsim("run " + ScenePath("landing.toml") +
                              " --no-plots --log-every 100 --out " + (tmp.path() / "out").string());
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  const auto written = nlohmann::json::parse(ReadFile(tmp.path() / "out/summary.json"));
  EXPECT_EQ(written.at("flying_qualities").at("airborne").at("jerk_max_mps3").get<double>(),
            sim::AirborneQualities(r.flying_qualities).jerk_max_mps3);
}

// The largest |a_x| and |jerk| of the nominal's pieces named `phase`.
std::pair<double, double> NominalExtremes(const guidance::NominalTrajectory& n,
                                          const std::string& phase) {
  double a = 0, j = 0;
  for (const guidance::NominalPhase& p : n.phases()) {
    if (p.name != phase) continue;
    a = std::max({a, std::abs(p.ax_mps2), std::abs(p.ax_mps2 + p.jx_mps3 * p.duration_s)});
    j = std::max(j, std::abs(p.jx_mps3));
  }
  return {a, j};
}

TEST(FlyingQualities, APointMassFliesTheNominalsAccelerationsAtTrim) {
  sim::SceneDef scene = LoadSceneNamed("landing.toml");
  scene.sim.model = plant::PlantModel::kPointMass;
  const sim::RunResult r = sim::RunScene(Model(), scene);
  ASSERT_EQ(r.status, sim::RunStatus::kLanded) << r.reason;
  const guidance::NominalTrajectory nominal(scene.nominal);
  const nlohmann::json summary = io::MakeSummary(scene, r);
  // Velocity = command, on the nominal: the accelerations of Figure 5's path as built, to
  // the 10 ms step's discretization.
  for (const char* phase : {"deceleration", "final-deceleration"}) {
    const auto [a, j] = NominalExtremes(nominal, phase);
    EXPECT_NEAR(PhaseFigures(summary, phase).at("ax_max_mps2").get<double>(), a, 2e-3) << phase;
    EXPECT_LT(PhaseFigures(summary, phase).at("az_max_mps2").get<double>(), 0.2) << phase;
  }
  EXPECT_NEAR(PhaseFigures(summary, "deceleration").at("ax_max_mps2").get<double>(),
              scene.nominal.flare_decel_mps2, 2e-3);
  const double final_jerk = NominalExtremes(nominal, "final-deceleration").second;
  EXPECT_GT(final_jerk, 0);
  EXPECT_NEAR(PhaseFigures(summary, "final-deceleration").at("jerk_max_mps3").get<double>(),
              final_jerk, 1e-3);
  EXPECT_LT(PhaseFigures(summary, "hold").at("ax_max_mps2").get<double>(), 2e-3);
  // A point mass is shown at the trim attitude of its velocity.
  EXPECT_LT(PhaseFigures(summary, "airborne").at("theta_off_trim_max_deg").get<double>(), 0.01);
}

// Flown to start-flare, and to touchdown with other terminal phases: the same states,
// bit for bit, until start-flare.
TEST(FlyingQualities, NothingBeforeStartFlareDependsOnTheTerminalPhases) {
  const char* runs[] = {"run10-nominal.toml",    "run11-high50.toml",     "run12-low50.toml",
                        "run13-slow10.toml",     "run14-fast10.toml",     "run15-climb5.toml",
                        "run16-sink5.toml",      "run19-tailwind10.toml", "run20-headwind10.toml",
                        "run21-shear_tail.toml", "run22-shear_head.toml", "run23-downdraft5.toml",
                        "run24-updraft5.toml",   "run25-heavy10.toml",    "run26-light10.toml"};
  std::vector<sim::SceneDef> scenes;
  for (const char* name : runs) {
    scenes.push_back(LoadSceneNamed(name));
    scenes.push_back(
        io::LoadScene(ScenePath(name), {"sim.stop=touchdown", "nominal.flare_decel_mps2=1.1",
                                        "nominal.decel_ramp_s=3", "nominal.hold_s=10"}));
  }
  const std::vector<sim::RunResult> results = sim::RunScenes(Model(), scenes, 0);
  for (std::size_t k = 0; k < results.size(); k += 2) {
    const sim::RunResult &flare = results[k], &landing = results[k + 1];
    const std::string name = scenes[k].name;
    ASSERT_TRUE(flare.passed_stop_x && landing.passed_stop_x) << name;
    EXPECT_EQ(flare.terminal.errors.dh_m, landing.terminal.errors.dh_m) << name;
    EXPECT_EQ(flare.terminal.errors.dvx_mps, landing.terminal.errors.dvx_mps) << name;
    EXPECT_EQ(flare.terminal.errors.dvz_mps, landing.terminal.errors.dvz_mps) << name;
    ASSERT_LE(flare.log.size(), landing.log.size()) << name;
    // Every state and what was computed from it, but the last: there, past the switch
    // range, the landing's terminal law takes over.
    for (std::size_t i = 0; i + 1 < flare.log.size(); ++i) {
      const sim::LogRow &a = flare.log[i], &b = landing.log[i];
#define VTOL_EXPECT_SAME_FIELD(field) \
  ASSERT_EQ(a.field, b.field) << name << ": " #field " at t = " << a.t_s;
      VTOL_LOG_NUMBER_COLUMNS(VTOL_EXPECT_SAME_FIELD)
#undef VTOL_EXPECT_SAME_FIELD
    }
    const sim::LogRow &a = flare.log.back(), &b = landing.log[flare.log.size() - 1];
    EXPECT_EQ(a.x_m, b.x_m) << name;
    EXPECT_EQ(a.z_m, b.z_m) << name;
    EXPECT_EQ(a.vx_mps, b.vx_mps) << name;
    EXPECT_EQ(a.vz_mps, b.vz_mps) << name;
    EXPECT_EQ(a.theta_deg, b.theta_deg) << name;
    EXPECT_EQ(a.q_dps, b.q_dps) << name;
  }
}

TEST(Envelope, ARunInsideTheTablesReportsNone) {
  const sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  const sim::RunResult r = sim::RunScene(Model(), scene);
  EXPECT_EQ(r.envelope.seconds_outside, 0);
  EXPECT_FALSE(r.envelope.speed);
  EXPECT_FALSE(r.envelope.descent_rate);
  EXPECT_TRUE(r.warnings.empty());
  const nlohmann::json e = io::MakeSummary(scene, r).at("envelope");
  EXPECT_EQ(e.at("seconds_outside"), 0.0);
  EXPECT_TRUE(e.at("worst").empty());
  for (const sim::LogRow& row : r.log) {
    ASSERT_EQ(row.vx_beyond_table_mps, 0) << row.t_s;
    ASSERT_EQ(row.vz_beyond_table_mps, 0) << row.t_s;
  }
}

// The state furthest beyond the grid in one log column, among the states flown (all rows
// but the last, whose step was never taken).
const sim::LogRow& FurthestBeyond(const std::vector<sim::LogRow>& log,
                                  double sim::LogRow::*beyond) {
  const auto flown_end = log.end() - 1;
  return *std::max_element(log.begin(), flown_end, [&](const sim::LogRow& a, const sim::LogRow& b) {
    return std::abs(a.*beyond) < std::abs(b.*beyond);
  });
}

TEST(Envelope, ATailwindAndASinkAreReportedWhereTheLogHasThemFurthestOut) {
  // A 30 m/s tailwind puts the air-relative speed behind the tables' 0 kt for most of the
  // approach, and a start at 12 m/s of descent beyond their 1500 ft/min.
  const sim::SceneDef scene = io::LoadScene(ScenePath("run10-nominal.toml"),
                                            {"wind.wx_mps=30", "initial.vz_offset_mps=12"});
  const sim::RunResult r = sim::RunScene(Model(), scene);
  ASSERT_TRUE(r.passed_stop_x) << r.reason;
  const tables::TrimTable& table = Model().trim;
  double outside_s = 0;
  for (std::size_t i = 0; i + 1 < r.log.size(); ++i) {
    const sim::LogRow& row = r.log[i];
    const auto beyond = [](const std::vector<double>& breakpoints, double v) {
      return v < breakpoints.front() || v > breakpoints.back();
    };
    const bool out = beyond(table.speeds_mps(), row.vx_air_mps) ||
                     beyond(table.descent_rates_mps(), row.vz_air_mps);
    EXPECT_EQ(out, row.vx_beyond_table_mps != 0 || row.vz_beyond_table_mps != 0) << row.t_s;
    if (out) outside_s += scene.sim.dt_s;
  }
  EXPECT_NEAR(r.envelope.seconds_outside, outside_s, 1e-9);
  EXPECT_GT(outside_s, 60);
  const nlohmann::json worst = io::MakeSummary(scene, r).at("envelope").at("worst");
  ASSERT_EQ(worst.size(), 2u);
  const struct {
    const char* quantity;
    double sim::LogRow::*value;
    double sim::LogRow::*beyond;
    double limit_mps;
  } quantities[] = {
      {"vx_air_mps", &sim::LogRow::vx_air_mps, &sim::LogRow::vx_beyond_table_mps, 0.0},
      {"vz_air_mps", &sim::LogRow::vz_air_mps, &sim::LogRow::vz_beyond_table_mps,
       1500 * units::kMpsPerFpm}};
  for (const auto& q : quantities) {
    const sim::LogRow& furthest = FurthestBeyond(r.log, q.beyond);
    const auto it = std::find_if(worst.begin(), worst.end(), [&](const nlohmann::json& w) {
      return w["quantity"] == q.quantity;
    });
    ASSERT_NE(it, worst.end()) << q.quantity;
    EXPECT_EQ((*it)["value_mps"].get<double>(), furthest.*q.value) << q.quantity;
    EXPECT_NEAR((*it)["limit_mps"].get<double>(), q.limit_mps, 1e-9) << q.quantity;
    EXPECT_NEAR((*it)["by_mps"].get<double>(), std::abs(furthest.*q.beyond), 1e-12) << q.quantity;
    EXPECT_EQ((*it)["t_s"].get<double>(), furthest.t_s) << q.quantity;
    EXPECT_EQ((*it)["x_m"].get<double>(), furthest.x_m) << q.quantity;
    EXPECT_EQ((*it)["phase"], std::string(furthest.phase)) << q.quantity;
  }
  // Furthest first; and the run ends saying so.
  EXPECT_GE(worst[0]["by_mps"].get<double>(), worst[1]["by_mps"].get<double>());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("below the tables' lowest speed (0 kt)"), std::string::npos)
      << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("above the tables' highest rate of descent (1500 ft/min)"),
            std::string::npos)
      << r.warnings[0];
}

// The hover and the vertical descent fly V_x = 0, the speed table's first breakpoint: they
// wander cm/s behind it, which the summary counts but no warning calls leaving the tables.
TEST(Envelope, TheHoverSitsOnTheSpeedTablesFirstBreakpoint) {
  const sim::RunResult r = sim::RunScene(Model(), LoadSceneNamed("landing.toml"));
  EXPECT_GT(r.envelope.seconds_outside, 0);
  EXPECT_EQ(r.envelope.seconds_beyond_tolerance, 0);
  EXPECT_FALSE(r.envelope.descent_rate);
  ASSERT_TRUE(r.envelope.speed);
  EXPECT_LT(r.envelope.speed->By(), base::kTableExcessTolerance_mps);
  EXPECT_TRUE(r.warnings.empty());
  bool decelerated = false;  // outside only from the end of the final deceleration on
  for (std::size_t i = 0; i + 1 < r.log.size(); ++i) {
    const std::string phase = r.log[i].phase;
    decelerated = decelerated || phase == "final-deceleration";
    if (r.log[i].vx_beyond_table_mps != 0) {
      EXPECT_TRUE(decelerated) << phase;
    }
  }
}

}  // namespace
}  // namespace vtol::test
