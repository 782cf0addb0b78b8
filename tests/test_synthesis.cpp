// Guidance synthesis: the nominal trajectory of Figure 5, the Riccati gains of eqs. (14),
// (18)-(19) against closed forms and Table 3, and flights to touchdown.
#include <gtest/gtest.h>

#include <cmath>

#include "guidance/nominal_trajectory.h"
#include "guidance/synthesis.h"
#include "helpers.h"
#include "sim/batch.h"
#include "sim/guidance_setup.h"
#include "sim/run.h"

namespace vtol::test {
namespace {

using guidance::NominalTrajectory;

TEST(Nominal, PassesThroughTheReportsPointsAndEndsAtTouchdown) {
  const NominalTrajectory n;
  EXPECT_NEAR(-n.AtRange(-3000).z_m, 250, 1e-9);
  EXPECT_NEAR(-n.AtRange(-2600).z_m, 230, 1e-6);  // 20 m lost in the transition
  EXPECT_NEAR(n.AtRange(-2600).vz_mps, 2.5, 1e-6);
  EXPECT_NEAR(-n.AtRange(-600).z_m, 30, 1e-6);  // start-flare, as Table 3
  const auto& flare = n.phases()[n.PhaseIndex("flare")];
  EXPECT_NEAR(flare.x0_m, -600, 1e-9);
  const auto& hold = n.phases()[n.PhaseIndex("hold")];
  EXPECT_NEAR(-hold.z0_m, 10, 1e-9);  // levelled off at 10 m
  EXPECT_NEAR(hold.vx0_mps, 5, 1e-9);
  EXPECT_NEAR(hold.vz0_mps, 0, 1e-9);
  EXPECT_EQ(hold.duration_s, 20);
  const auto& hover = n.phases()[n.PhaseIndex("hover")];
  EXPECT_NEAR(hover.x0_m, 0, 1e-9);
  EXPECT_NEAR(hover.vx0_mps, 0, 1e-9);
  const auto end = n.AtTime(n.duration_s());
  EXPECT_NEAR(end.x_m, 0, 1e-9);
  EXPECT_NEAR(end.z_m, 0, 1e-9);
  EXPECT_GT(end.vz_mps, 0);  // still descending when it meets the ground
}

TEST(Nominal, PositionAndVelocityAreContinuousAtEveryPhaseBoundary) {
  const NominalTrajectory n;
  const double eps = 1e-7;
  for (std::size_t i = 1; i < n.phases().size(); ++i) {
    const double t = n.phases()[i].t0_s;
    const auto a = n.AtTime(t - eps), b = n.AtTime(t + eps);
    EXPECT_NEAR(a.x_m, b.x_m, 1e-5) << n.phases()[i].name;
    EXPECT_NEAR(a.z_m, b.z_m, 1e-5) << n.phases()[i].name;
    EXPECT_NEAR(a.vx_mps, b.vx_mps, 1e-5) << n.phases()[i].name;
    EXPECT_NEAR(a.vz_mps, b.vz_mps, 1e-5) << n.phases()[i].name;
  }
}

// G B^-1 G^T of eq. (14), written out here from eqs. (5) and (11).
double Gbg(const NominalTrajectory& n, const guidance::SynthesisWeights& w, double span, double x) {
  const auto s = n.AtRange(x);
  const double g1 = -s.vz_mps / (s.vx_mps * s.vx_mps), g2 = 1 / s.vx_mps;
  return span * (g1 * g1 * w.dvxc_0_mps * w.dvxc_0_mps + g2 * g2 * w.dvzc_0_mps * w.dvzc_0_mps);
}

// With dz_0 -> infinity (A ~ 0) the Riccati equation has the closed form
// 1/S(x) = 1/S_f + integral from x to x_f of G B^-1 G^T, here by composite Simpson on a
// 0.05 m grid (the integrand is smooth within each phase).
double ClosedFormS(const NominalTrajectory& n, const guidance::SynthesisWeights& w, double span,
                   double x, double xf) {
  const int m = static_cast<int>(std::lround((xf - x) / 0.05));
  const double h = (xf - x) / m;
  double integral = Gbg(n, w, span, x) + Gbg(n, w, span, xf);
  for (int k = 1; k < m; ++k) integral += (k % 2 ? 4 : 2) * Gbg(n, w, span, x + k * h);
  integral *= h / 3;
  const double s_f = 1 / (w.dz_f_m * w.dz_f_m);  // eq. (9)
  return 1 / (1 / s_f + integral);
}

TEST(Riccati, MatchesTheClosedFormWhenEnRouteErrorsAreFree) {
  const NominalTrajectory n;
  const guidance::SynthesisWeights w = Model().weights;
  ASSERT_EQ(w.dz_0_m, 1e10);
  const double xi = -3500, xf = -600, span = xf - xi;
  const auto gains = guidance::SynthesizeRangeGains(n, w, xi, xf, 1.0);
  double worst = 0;
  for (double x :
       {-3500.0, -3200.0, -3000.0, -2800.0, -2600.0, -2000.0, -1400.0, -900.0, -700.0, -601.0}) {
    const double expected = ClosedFormS(n, w, span, x, xf);
    const auto& g = gains[static_cast<std::size_t>(std::lround(x - xi))];
    ASSERT_NEAR(g.x_m, x, 1e-9);
    worst = std::max(worst, std::abs(g.s - expected) / expected);
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Riccati, MatchesTheClosedFormAlongAnApproachOfItsOwn) {
  // The same independent check along a 35-knot approach and a 6-degree glide: the gains a
  // scene with its own nominal flies (scene_file: the synthesized schedule by default).
  guidance::NominalParams slow, steep;
  slow.cruise_vx_mps = 18;
  steep.glide_vz_mps = 25 * std::tan(6 * M_PI / 180);
  const guidance::SynthesisWeights w = Model().weights;
  for (const guidance::NominalParams& p : {slow, steep}) {
    const NominalTrajectory n(p);
    const double xi = p.start_x_m, xf = n.FlareStartX(), span = xf - xi;
    const auto gains = guidance::SynthesizeRangeGains(n, w, xi, xf, 1.0);
    double worst = 0;
    for (double frac : {0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.99}) {
      // The samples lie 1 m apart; check the one nearest this fraction of the way, where
      // it lies.
      const auto& g = gains[static_cast<std::size_t>(
          std::lround(frac * static_cast<double>(gains.size() - 1)))];
      const double expected = ClosedFormS(n, w, span, g.x_m, xf);
      worst = std::max(worst, std::abs(g.s - expected) / expected);
    }
    EXPECT_LT(worst, 1e-4) << p.cruise_vx_mps << " m/s, glide " << p.glide_vz_mps << " m/s";
    RecordProperty(p.cruise_vx_mps < 25 ? "worst_35kt" : "worst_6deg", std::to_string(worst));
  }
}

TEST(Riccati, GainsOnTheGlideSlopeMatchTheirAnalyticValues) {
  // On the glide (V_xcn = 25, V_zcn = 2.5 m/s, constant) the closed form is explicit:
  // C_Vz = span dVzc0^2 / (V_x (1/S_f + q (x_f - x))), C_Vx = -(V_z / V_x) (dVxc0/dVzc0)^2 C_Vz.
  const NominalTrajectory n;
  const auto w = Model().weights;
  const double span = 2900, vx = 25, vz = 2.5;
  const double q = span * (vz * vz / std::pow(vx, 4) * 0.01 + 0.01 / (vx * vx));
  const auto gains = guidance::SynthesizeRangeGains(n, w, -3500, -600, 1.0);
  for (double x : {-2400.0, -1800.0, -1000.0, -700.0, -600.0}) {
    const double cvz = span * 0.01 / (vx * (1 + q * (-600 - x)));
    const auto& g = gains[static_cast<std::size_t>(std::lround(x + 3500))];
    EXPECT_NEAR(g.cvz_per_s, cvz, 1e-6 * cvz) << x;
    EXPECT_NEAR(g.cvx_per_s, -(vz / vx) * cvz, 1e-6 * cvz) << x;
  }
}

TEST(Riccati, EarlyGainsAreWithinTwoPercentOfTable3) {
  const auto gains =
      guidance::SynthesizeRangeGains(NominalTrajectory(), Model().weights, -3500, -600, 1.0);
  for (const auto& p : Model().schedule.points()) {
    if (p.x_m > -2600) continue;  // nearer start-flare Table 3 is a piecewise-linear fit
    const auto& g = gains[static_cast<std::size_t>(std::lround(p.x_m + 3500))];
    EXPECT_NEAR(g.cvz_per_s, p.cvz_per_s, 0.02 * p.cvz_per_s) << p.x_m;
    if (p.cvx_per_s != 0) {
      EXPECT_NEAR(g.cvx_per_s, p.cvx_per_s, 0.02 * std::abs(p.cvx_per_s)) << p.x_m;
    } else {
      EXPECT_NEAR(g.cvx_per_s, 0, 1e-12) << p.x_m;  // level flight: V_zcn = 0
    }
  }
}

TEST(Riccati, TimeIndexedGainsMatchTheScalarClosedForm) {
  // dS/dt = S^2/B - A backward from S_f: S(tau) = r (S_f + r th) / (r + S_f th), r = sqrt(AB),
  // th = tanh(sqrt(A/B) tau), tau = t_f - t.
  const double T = 100;
  for (double dp_f : {0.0, 0.5, 5.0}) {
    const guidance::AxisWeights w{2.0, 0.5, dp_f};
    const auto g = guidance::SynthesizeTimeGains(w, w, T, 0.1);
    const double a = 1 / (T * 4.0), b = 1 / (T * 0.25), r = std::sqrt(a * b), k = std::sqrt(a / b);
    const double sf = dp_f > 0 ? 1 / (dp_f * dp_f) : 0;
    for (double t : {0.0, 50.0, 90.0, 99.0, 100.0}) {
      const double th = std::tanh(k * (T - t));
      const double s = r * (sf + r * th) / (r + sf * th);
      const auto& sample = g[static_cast<std::size_t>(std::lround(t / 0.1))];
      EXPECT_NEAR(sample.cx_per_s, s / b, 1e-6 * (s / b) + 1e-12) << dp_f << " " << t;
    }
  }
}

sim::SceneDef ToTouchdown(const char* scene) {
  sim::SceneDef s = LoadSceneNamed(scene);
  s.sim.stop = sim::SceneDef::Sim::Stop::kTouchdown;
  return s;
}

TEST(Touchdown, NominalApproachLandsOnTheSpotAndComesToRest) {
  const sim::RunResult r = sim::RunScene(Model(), ToTouchdown("run10-nominal.toml"));
  ASSERT_EQ(r.status, sim::RunStatus::kLanded) << r.reason;
  ASSERT_TRUE(r.touchdown);
  const auto& td = *r.touchdown;
  EXPECT_LT(std::abs(td.x_m), 2.0);
  EXPECT_LT(td.vz_mps, 0.5);
  EXPECT_GT(td.vz_mps, 0.0);
  EXPECT_LE(td.max_penetration_m, 0.05);
  EXPECT_LE(td.max_bounce_m, 0.10);
  const auto& last = r.log.back();
  EXPECT_LT(std::abs(last.vx_mps) + std::abs(last.vz_mps), 0.02) << "at rest";
  EXPECT_NEAR(last.dc_cm, 0, 1e-12) << "collective down";
  // At rest the gear carries the whole weight (the rotor's trim force is gone with the
  // collective at 0 only in part: the near-trim model keeps lift at zero collective).
  EXPECT_GT(last.gear_load_N, 0.5 * last.mass_kg * 9.80665);
  // It also passed start-flare on the way, with Table 4's terminal errors.
  EXPECT_NEAR(r.terminal.errors.dh_m, 0, 0.02);
}

TEST(Touchdown, TheLogNamesEveryPhaseInTurnAndWhereItBegins) {
  const sim::RunResult r = sim::RunScene(Model(), ToTouchdown("run10-nominal.toml"));
  ASSERT_EQ(r.status, sim::RunStatus::kLanded) << r.reason;
  std::vector<std::string> phases;
  std::vector<const sim::LogRow*> first_rows;
  for (const sim::LogRow& row : r.log) {
    if (phases.empty() || phases.back() != row.phase) {
      phases.emplace_back(row.phase);
      first_rows.push_back(&row);
    }
  }
  const std::vector<std::string> expected = {
      "level", "transition",    "glide",   "flare",    "deceleration", "hold", "final-deceleration",
      "hover", "descent-onset", "descent", "on-ground"};
  ASSERT_EQ(phases, expected);
  // The range-indexed phases begin at Figure 5's ranges, the flare where Table 3 ends.
  EXPECT_NEAR(first_rows[1]->x_m, -3000.0, 0.5);
  EXPECT_NEAR(first_rows[2]->x_m, -2600.0, 0.5);
  EXPECT_NEAR(first_rows[3]->x_m, -600.0, 0.5);
  // On the ground from the first contact: the gear carries load from that row on. The
  // touchdown is the state one step before, the impact the contact step starts from.
  EXPECT_NEAR(first_rows.back()->t_s, r.touchdown->t_s + 0.01, 1e-9);
  EXPECT_NEAR(first_rows.back()[-1].vz_mps, r.touchdown->vz_mps, 1e-12);
  EXPECT_GT(first_rows.back()->gear_load_N, 0.0);
}

TEST(Touchdown, EveryTable4RunButTheUpdraftLands) {
  std::vector<sim::SceneDef> scenes;
  for (const char* s :
       {"run11-high50.toml", "run12-low50.toml", "run13-slow10.toml", "run14-fast10.toml",
        "run15-climb5.toml", "run16-sink5.toml", "run19-tailwind10.toml", "run20-headwind10.toml",
        "run21-shear_tail.toml", "run22-shear_head.toml", "run23-downdraft5.toml",
        "run25-heavy10.toml", "run26-light10.toml"}) {
    scenes.push_back(ToTouchdown(s));
  }
  const auto results = sim::RunScenes(Model(), scenes, 0);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const auto& r = results[i];
    ASSERT_EQ(r.status, sim::RunStatus::kLanded) << scenes[i].name << ": " << r.reason;
    ASSERT_TRUE(r.touchdown) << scenes[i].name;
    EXPECT_EQ(r.touchdown->outcome, sim::LandingOutcome::kLanded) << scenes[i].name;
    EXPECT_LT(std::abs(r.touchdown->x_m), 2.0) << scenes[i].name;
    EXPECT_LT(r.touchdown->vz_mps, 0.5) << scenes[i].name;
    EXPECT_LE(r.touchdown->max_penetration_m, 0.05) << scenes[i].name;
    EXPECT_LE(r.touchdown->max_bounce_m, 0.10) << scenes[i].name;
  }
}

TEST(SynthesizedSchedule, DoesNoWorseThanTwiceTheStoredOneOnRuns11And12) {
  for (const char* name : {"run11-high50.toml", "run12-low50.toml"}) {
    sim::SceneDef stored = LoadSceneNamed(name), synth = stored;
    synth.guidance.schedule = sim::SceneDef::Guidance::Schedule::kSynthesized;
    const auto a = sim::RunScene(Model(), stored), b = sim::RunScene(Model(), synth);
    EXPECT_LE(std::abs(b.terminal.errors.dh_m), 2 * std::abs(a.terminal.errors.dh_m)) << name;
  }
}

}  // namespace
}  // namespace vtol::test
