// `vtolsim compare`: the plant models flown on one scene and compared state to state, the
// approach along range and the terminal phases against time; and every plant touching down
// by the same criterion, the gear's height.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "helpers.h"
#include "sim/compare.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

const guidance::NominalTrajectory& Nominal() {
  static const guidance::NominalTrajectory nominal;  // Figure 5's: the phase names logs carry
  return nominal;
}

const char* PhaseName(const char* name) {
  return Nominal().phases().at(static_cast<std::size_t>(Nominal().PhaseIndex(name))).name;
}

// A landing's last minute as a log, a row a second from t0_s: the hold closing on x = 0 at
// 1 m/s, a 10 s hover at 10 m, a descent at 0.5 m/s.
std::vector<sim::LogRow> SyntheticLanding(double t0_s) {
  std::vector<sim::LogRow> log;
  auto row = [&](double t, double x, double h, double vx, double vz, const char* phase) {
    sim::LogRow r{};
    r.t_s = t0_s + t;
    r.x_m = x;
    r.h_m = h;
    r.vx_mps = vx;
    r.vz_mps = vz;
    r.phase = PhaseName(phase);
    log.push_back(r);
  };
  for (int i = 0; i < 20; ++i) row(i, -20 + i, 10, 1, 0, "hold");
  for (int i = 0; i < 10; ++i) row(20 + i, 0, 10, 0, 0, "hover");
  for (int i = 0; i < 20; ++i) row(30 + i, 0, 10 - 0.5 * i, 0, 0.5, "descent");
  return log;
}

TEST(Compare, AnOffsetInTheHoverIsATimeDifferenceNotARangeOne) {
  const std::vector<sim::LogRow> a = SyntheticLanding(0);
  std::vector<sim::LogRow> b = a;
  for (sim::LogRow& r : b) {
    if (std::string_view(r.phase) != "hold") r.x_m += 0.5;  // still increasing into the hover
  }
  const sim::PlantComparison c = sim::CompareLogs({&a, &b}, Nominal(), 1.0, 0.5);
  for (const sim::LogSplit& s : c.splits) {
    EXPECT_EQ(s.range_rows, 20u);
    ASSERT_TRUE(s.origin_t_s);
    EXPECT_EQ(*s.origin_t_s, 20);
  }
  ASSERT_EQ(c.along_range.grid.front(), -20);
  ASSERT_EQ(c.along_range.grid.back(), -1);
  const sim::ComparedState range = sim::MaxDifferences(c.along_range)[1];
  EXPECT_EQ(range.h_m, 0);
  EXPECT_EQ(range.vx_mps, 0);
  EXPECT_EQ(range.vz_mps, 0);
  ASSERT_EQ(c.against_time.grid.front(), 0);
  ASSERT_EQ(c.against_time.grid.back(), 29);  // through the descent
  const sim::ComparedState time = sim::MaxDifferences(c.against_time)[1];
  EXPECT_DOUBLE_EQ(time.x_m, 0.5);
  EXPECT_EQ(time.h_m, 0);
  EXPECT_EQ(time.vx_mps, 0);
  EXPECT_EQ(time.vz_mps, 0);
}

TEST(Compare, EachLogIsTimedFromItsOwnHover) {
  // The same landing 3 s later, as after a slower approach: the same states, no difference.
  const std::vector<sim::LogRow> a = SyntheticLanding(0), b = SyntheticLanding(3);
  const sim::PlantComparison c = sim::CompareLogs({&a, &b}, Nominal(), 1.0, 0.5);
  EXPECT_EQ(*c.splits[1].origin_t_s, 23);
  ASSERT_EQ(c.against_time.grid.size(), 59u);
  const sim::ComparedState d = sim::MaxDifferences(c.against_time)[1];
  EXPECT_EQ(d.x_m + d.h_m + d.vx_mps + d.vz_mps, 0);
}

TEST(Compare, TheRangePartEndsWhereXStopsIncreasing) {
  std::vector<sim::LogRow> log = SyntheticLanding(0);
  log[15].x_m = log[14].x_m;  // an overshoot's turn before the hover
  const sim::LogSplit s = sim::SplitLog(log, Nominal());
  EXPECT_EQ(s.range_rows, 15u);
  EXPECT_EQ(*s.origin_t_s, 20);  // the time part starts 5 s before its origin
  // A log that never hovers (a start-flare run, a crash on the approach) has no time part.
  log.resize(12);
  EXPECT_FALSE(sim::SplitLog(log, Nominal()).origin_t_s);
  const std::vector<sim::LogRow> landed = SyntheticLanding(0);
  EXPECT_TRUE(sim::CompareLogs({&landed, &log}, Nominal(), 1, 1).against_time.grid.empty());
}

TEST(Compare, InterpolatesAtARangeOrATimeFromAnOrigin) {
  std::vector<sim::LogRow> log(2, sim::LogRow{});
  log[0].t_s = 100;
  log[0].h_m = 100;
  log[1].t_s = 110;
  log[1].x_m = 10;
  log[1].h_m = 90;
  sim::ComparedState s;
  ASSERT_TRUE(sim::InterpolateAt(log, &sim::LogRow::x_m, 0, 2.5, &s));
  EXPECT_DOUBLE_EQ(s.h_m, 97.5);
  EXPECT_FALSE(sim::InterpolateAt(log, &sim::LogRow::x_m, 0, 11, &s));
  ASSERT_TRUE(sim::InterpolateAt(log, &sim::LogRow::t_s, 100, 5, &s));
  EXPECT_DOUBLE_EQ(s.x_m, 5);
  EXPECT_DOUBLE_EQ(s.h_m, 95);
  EXPECT_FALSE(sim::InterpolateAt(log, &sim::LogRow::t_s, 100, -1, &s));
}

sim::RunResult Fly(const char* scene, plant::PlantModel m) {
  sim::SceneDef s = LoadSceneNamed(scene);
  s.sim.model = m;
  return sim::RunScene(Model(), s);
}

TEST(Compare, RigidBodyAndPointMassAgreeWithinAMetreOnTheNominal) {
  const sim::RunResult rigid = Fly("run10-nominal.toml", plant::PlantModel::kRigid);
  const sim::RunResult point = Fly("run10-nominal.toml", plant::PlantModel::kPointMass);
  const auto c = sim::CompareLogs({&rigid.log, &point.log}, Nominal(), 5.0, 0.1);
  ASSERT_GT(c.along_range.grid.size(), 500u);
  EXPECT_TRUE(c.against_time.grid.empty());  // a start-flare run has no terminal phases
  const auto worst = sim::MaxDifferences(c.along_range);
  EXPECT_LT(worst[1].h_m, 1.0);
  EXPECT_GT(worst[1].h_m, 0.0) << "the models are different; identical logs prove nothing";
}

// The [gear] of vehicles/yhc-1a.toml, read here on its own (key -> value).
std::map<std::string, double> GearFile() {
  std::ifstream in(DataDir() / "vehicles" / "yhc-1a.toml");
  std::map<std::string, double> q;
  std::string line;
  bool gear = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') gear = line == "[gear]";
    const auto eq = line.find(" = ");
    if (gear && eq != std::string::npos) q[line.substr(0, eq)] = std::stod(line.substr(eq + 3));
  }
  return q;
}

// The lowest tyre bottom's height above the runway for a c.g. at h_m pitched theta_deg.
double LowestTyre(double h_m, double theta_deg) {
  static const std::map<std::string, double> g = GearFile();
  const double th = theta_deg * std::numbers::pi / 180;
  double lowest = INFINITY;
  for (const char* leg : {"fore_x_m", "aft_x_m"}) {
    lowest = std::min(lowest, h_m + g.at(leg) * std::sin(th) - g.at("z_m") * std::cos(th));
  }
  return lowest;
}

TEST(Compare, EveryPlantTouchesDownWhenItsTyresMeetTheRunway) {
  const sim::RunResult rigid = Fly("landing.toml", plant::PlantModel::kRigid);
  const sim::RunResult point = Fly("landing.toml", plant::PlantModel::kPointMass);
  for (const sim::RunResult* r : {&rigid, &point}) {
    ASSERT_EQ(r->status, sim::RunStatus::kLanded) << r->reason;
    // The touchdown is the state the contact step started from: tyres above the runway
    // there, on it (or in it) one step later.
    std::size_t i = 0;
    while (r->log[i].t_s < r->touchdown->t_s) ++i;
    const sim::LogRow& before = r->log[i];
    const sim::LogRow& after = r->log[i + 1];
    EXPECT_GT(LowestTyre(before.h_m, before.theta_deg), 0);
    EXPECT_LE(LowestTyre(after.h_m, after.theta_deg), 0);
    EXPECT_GT(before.h_m, 2.0);  // the c.g. is the gear's height up, not on the runway
  }
  // Both fly the same time-indexed descent at 0.3 m/s: 0.1 s is 3 cm of it, against the
  // 7.7 s (the 2.3 m of the gear) when the point mass came down to its c.g.
  EXPECT_NEAR(point.touchdown->t_s, rigid.touchdown->t_s, 0.1);
}

TEST(Cli, CompareWritesEveryModelAndTheDifferences) {
  TempDir tmp;
  const auto out = tmp.path() / "cmp";
  const auto r = RunVtolsim("compare " + ScenePath("run11-high50.toml") + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* m : {"rigid", "point-mass", "point-mass-lag"}) {
    EXPECT_TRUE(fs::exists(out / m / "log.csv")) << m;
  }
  const std::string csv = ReadFile(out / "compare.csv");
  EXPECT_EQ(csv.substr(0, csv.find(',')), "x_m");
  EXPECT_NE(csv.find("dh_point_mass_m"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "compare_time.csv"));  // a start-flare run
  const auto j = nlohmann::json::parse(ReadFile(out / "compare.json"));
  ASSERT_EQ(j["models"].size(), 3u);
  EXPECT_EQ(j["models"][1]["model"], "point-mass");
  const auto& d = j["models"][1]["max_difference_from_rigid"];
  EXPECT_LT(d["along_range"]["h_m"].get<double>(), 5.0);
  EXPECT_TRUE(d["against_time"].is_null());
  EXPECT_TRUE(j["against_time"].is_null());
}

TEST(Cli, ALandingCompareTimesTheTerminalPhases) {
  TempDir tmp;
  const auto out = tmp.path() / "cmp";
  const auto r =
      RunVtolsim("compare " + ScenePath("landing.toml") + " --no-plots --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("against time"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(out / "compare.json"));
  for (const auto& m : j["models"]) {
    EXPECT_EQ(m["touchdown"]["outcome"], "landed") << m["model"];
    EXPECT_TRUE(m["time_origin_s"].is_number()) << m["model"];
  }
  // The perfect autopilot flies the hover and the descent within 5 cm of the rigid body
  // (the row at x = 0 used to report 7.71 m: the one on its gear, the other still hovering).
  const auto& d = j["models"][1]["max_difference_from_rigid"]["against_time"];
  EXPECT_LT(d["h_m"].get<double>(), 0.05);
  EXPECT_GT(d["h_m"].get<double>(), 0.0);
  // The grid ends at the first plant to stop (the point mass, at its touchdown): both there.
  const auto t = CsvColumn(out / "compare_time.csv", "t_s");
  const auto dh = CsvColumn(out / "compare_time.csv", "dh_point_mass_m");
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.back(), j["against_time"]["to_s"].get<double>());
  EXPECT_LT(std::abs(dh.back()), 0.01);
}

}  // namespace
}  // namespace vtol::test
