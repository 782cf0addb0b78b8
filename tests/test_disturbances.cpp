// The disturbances and errors of a scene (sim/wind.h, sim/gusts.h, sim/turbulence_field.h,
// sim/navigation.h) against their closed forms, their statistics and the runs they leave
// alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include "base/input_error.h"
#include "helpers.h"
#include "io/scene_file.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

// tests/data/table4_terminal_errors.csv: each Table 4 scene's terminal errors as vtolsim
// flew them before the disturbances existed (commit fbd2c6a), in 17 significant digits.
struct Terminal {
  std::string scene;
  double dh_m, dvx_mps, dvz_mps;
};

std::vector<Terminal> StoredTable4() {
  std::ifstream in(DataDir() / "tests" / "data" / "table4_terminal_errors.csv");
  std::string line;
  std::getline(in, line);  // the header
  std::vector<Terminal> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Terminal t;
    std::string v;
    std::getline(fields, t.scene, ',');
    std::getline(fields, v, ',');
    t.dh_m = std::stod(v);
    std::getline(fields, v, ',');
    t.dvx_mps = std::stod(v);
    std::getline(fields, v, ',');
    t.dvz_mps = std::stod(v);
    rows.push_back(t);
  }
  return rows;
}

TEST(Disturbances, WithEveryDisturbanceOffTable4IsUnchanged) {
  const std::vector<Terminal> stored = StoredTable4();
  ASSERT_EQ(stored.size(), 15u);
  for (const Terminal& t : stored) {
    // Off, and off by keys that say so: a zero gust, no turbulence, perfect navigation.
    for (const std::vector<std::string>& settings :
         {std::vector<std::string>{},
          std::vector<std::string>{"turbulence.model=off", "gust.1.start_x_m=-2000",
                                   "gust.1.length_m=100", "gust.1.amplitude_mps=0",
                                   "navigation.noise_hz=5", "navigation.seed=9"}}) {
      const sim::RunResult r = sim::RunScene(
          Model(), io::LoadScene(ScenePath(t.scene + ".toml"), settings), sim::WithoutLog());
      ASSERT_TRUE(r.passed_stop_x) << t.scene;
      EXPECT_NEAR(r.terminal.errors.dh_m, t.dh_m, 1e-12) << t.scene;
      EXPECT_NEAR(r.terminal.errors.dvx_mps, t.dvx_mps, 1e-12) << t.scene;
      EXPECT_NEAR(r.terminal.errors.dvz_mps, t.dvz_mps, 1e-12) << t.scene;
    }
  }
}

TEST(Disturbances, ATwoPointWindTableIsTheLinearShearOfRuns21And22) {
  for (const std::string name : {"run21-shear_tail", "run22-shear_head"}) {
    const sim::SceneDef shear = LoadSceneNamed(name + ".toml");
    sim::SceneDef table = shear;
    // The same wind as W_x = a + b h, given at h = 0 and 400 m (the approach lies between).
    table.wind.wx_mps = table.wind.wx_shear_per_s = 0;
    const double a = shear.wind.wx_mps, b = shear.wind.wx_shear_per_s;
    table.wind.profile = {{0, 400}, {}, {a, a + 400 * b}, {0, 0}};
    const sim::RunResult s = sim::RunScene(Model(), shear), t = sim::RunScene(Model(), table);
    ASSERT_TRUE(s.passed_stop_x && t.passed_stop_x);
    EXPECT_NEAR(t.terminal.errors.dh_m, s.terminal.errors.dh_m, 1e-12) << name;
    EXPECT_NEAR(t.terminal.errors.dvx_mps, s.terminal.errors.dvx_mps, 1e-12) << name;
    EXPECT_NEAR(t.terminal.errors.dvz_mps, s.terminal.errors.dvz_mps, 1e-12) << name;
    ASSERT_EQ(s.log.size(), t.log.size());
    for (std::size_t i = 0; i < s.log.size(); i += 97) {
      EXPECT_NEAR(t.log[i].wx_mps, a + b * s.log[i].h_m, 1e-12);
    }
  }
}

TEST(Disturbances, AProfileInterpolatesInAltitudeAndRangeAndHoldsItsEdges) {
  const sim::WindProfile p{{0, 100}, {-1000, 0}, {0, 10, 20, 40}, {1, 1, 3, 3}};
  EXPECT_DOUBLE_EQ(sim::ProfileWindAt(p, -1000, 50).wx_mps, 5);
  EXPECT_DOUBLE_EQ(sim::ProfileWindAt(p, 0, 50).wx_mps, 30);
  EXPECT_DOUBLE_EQ(sim::ProfileWindAt(p, -500, 25).wx_mps, 0.5 * 2.5 + 0.5 * 25);
  EXPECT_DOUBLE_EQ(sim::ProfileWindAt(p, -500, 25).wz_mps, 2);
  EXPECT_DOUBLE_EQ(sim::ProfileWindAt(p, -5000, -10).wx_mps, 0);  // held below and before
  EXPECT_DOUBLE_EQ(sim::ProfileWindAt(p, 300, 500).wx_mps, 40);   // and above and past
}

TEST(Disturbances, AOneCosineGustIsItsClosedFormAtEveryStep) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  const double x0 = -2500, length = 150, amplitude = 4;
  const double t0 = 20, duration = 3, amplitude_t = -2.5;
  scene.gusts = {
      {sim::DiscreteGust::Axis::kZ, sim::DiscreteGust::Start::kRange, x0, length, amplitude},
      {sim::DiscreteGust::Axis::kX, sim::DiscreteGust::Start::kTime, t0, duration, amplitude_t}};
  const sim::RunResult r = sim::RunScene(Model(), scene);
  ASSERT_TRUE(r.passed_stop_x);
  double peak_z = 0, peak_x = 0;
  for (const sim::LogRow& row : r.log) {
    const double s = row.x_m - x0, u = row.t_s - t0;
    const double w =
        s >= 0 && s <= length ? amplitude / 2 * (1 - std::cos(2 * M_PI * s / length)) : 0.0;
    const double v =
        u >= 0 && u <= duration ? amplitude_t / 2 * (1 - std::cos(2 * M_PI * u / duration)) : 0.0;
    ASSERT_EQ(row.gust_z_mps, w) << row.t_s;
    ASSERT_EQ(row.gust_x_mps, v) << row.t_s;
    ASSERT_EQ(row.wz_mps, w);
    peak_z = std::max(peak_z, row.gust_z_mps);
    peak_x = std::min(peak_x, row.gust_x_mps);
  }
  EXPECT_NEAR(peak_z, amplitude, 1e-3);
  EXPECT_NEAR(peak_x, amplitude_t, 1e-3);
}

sim::SceneDef Turbulent(double seed) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  scene.turbulence.model = sim::TurbulenceDef::Model::kDryden;
  scene.turbulence.intensity = sim::TurbulenceIntensity::kModerate;
  scene.turbulence.seed = seed;
  return scene;
}

bool SameLogs(const sim::RunResult& a, const sim::RunResult& b) {
  if (a.log.size() != b.log.size()) return false;
  for (std::size_t i = 0; i < a.log.size(); ++i) {
#define VTOL_SAME(name) \
  if (std::memcmp(&a.log[i].name, &b.log[i].name, sizeof(double)) != 0) return false;
    VTOL_LOG_NUMBER_COLUMNS(VTOL_SAME)
#undef VTOL_SAME
  }
  return true;
}

TEST(Disturbances, TheSameSeedFliesTheSameTurbulenceBitForBitAndAnotherDoesNot) {
  const sim::RunResult a = sim::RunScene(Model(), Turbulent(11));
  const sim::RunResult b = sim::RunScene(Model(), Turbulent(11));
  const sim::RunResult c = sim::RunScene(Model(), Turbulent(12));
  EXPECT_TRUE(SameLogs(a, b));
  EXPECT_FALSE(SameLogs(a, c));
  // Moderate turbulence: sigma_w = 0.1 W20 = 1.54 m/s at every altitude. Over two minutes
  // (12 scale lengths of 250 m) the sample's rms is of that size, within a factor of 3.
  double sum2 = 0;
  for (const sim::LogRow& row : a.log) sum2 += row.gust_z_mps * row.gust_z_mps;
  const double rms = std::sqrt(sum2 / static_cast<double>(a.log.size()));
  EXPECT_GT(rms, 0.5);
  EXPECT_LT(rms, 3.0);
}

TEST(Disturbances, ARunResumedFromItsStateContinuesBitForBitInTurbulenceAndNavigationErrors) {
  sim::SceneDef scene = Turbulent(5);
  scene.navigation.h.noise_sd = 0.5;
  scene.navigation.vx.drift_sd = 0.2;
  scene.navigation.delay_s = 0.05;
  sim::Simulation whole(Model(), scene);
  for (int i = 0; i < 3000; ++i) ASSERT_TRUE(whole.Step());
  sim::Simulation resumed(Model(), scene, whole.state());
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(whole.Step());
    ASSERT_TRUE(resumed.Step());
  }
  EXPECT_EQ(std::memcmp(&whole.state().turbulence, &resumed.state().turbulence,
                        sizeof(sim::TurbulenceState)),
            0);
  EXPECT_EQ(whole.kinematics().x_m, resumed.kinematics().x_m);
  EXPECT_EQ(whole.kinematics().z_m, resumed.kinematics().z_m);
  EXPECT_EQ(whole.signals().sensed.vx_mps, resumed.signals().sensed.vx_mps);
}

// A navigation system's measurements of a truth at rest, over n steps of dt.
std::vector<sim::NavAxes> ErrorsAtRest(const sim::NavigationDef& def, double dt, int n) {
  const plant::Kinematics truth{};
  sim::NavigationState s = sim::StartNavigation(def, truth, dt);
  std::vector<sim::NavAxes> errors;
  for (int k = 0; k < n; ++k) {
    if (k > 0) sim::AdvanceNavigation(def, k, truth, dt, s);
    const plant::Kinematics m = sim::Sensed(s, k, truth);
    errors.push_back({m.x_m, -m.z_m, m.vx_mps, m.vz_mps});
  }
  return errors;
}

double Mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double Autocorrelation(const std::vector<double>& v, std::size_t lag) {
  const double m = Mean(v);
  double c0 = 0, c = 0;
  for (std::size_t i = 0; i < v.size(); ++i) c0 += (v[i] - m) * (v[i] - m);
  for (std::size_t i = 0; i + lag < v.size(); ++i) c += (v[i] - m) * (v[i + lag] - m);
  return c / c0;
}

TEST(Navigation, MeasuredMinusTrueHasTheBiasTheNoiseAndTheDriftConfigured) {
  sim::NavigationDef def;
  def.x.bias = 3;         // x: a bias alone
  def.h.noise_sd = 0.8;   // h: white noise, a sample every 0.1 s (10 per second)
  def.vx.drift_sd = 0.4;  // V_x: a Gauss-Markov drift of 2 s
  def.vx.drift_tau_s = 2;
  def.vz.bias = -0.2;  // V_z: all three
  def.vz.noise_sd = 0.1;
  def.vz.drift_sd = 0.05;
  def.vz.drift_tau_s = 1;
  const double dt = 0.01;
  const int n = 400000;  // 4,000 s: 40,000 noise samples, 2,000 drift time constants
  const std::vector<sim::NavAxes> e = ErrorsAtRest(def, dt, n);
  std::vector<double> x, h, vx, vz, h_samples;
  for (int k = 0; k < n; ++k) {
    const sim::NavAxes& a = e[static_cast<std::size_t>(k)];
    x.push_back(a[0]);
    h.push_back(a[1]);
    vx.push_back(a[2]);
    vz.push_back(a[3]);
    if (k % 10 == 0) h_samples.push_back(a[1]);
  }
  for (const double v : x) ASSERT_EQ(v, 3);
  const auto sd = [](const std::vector<double>& v) {
    const double m = Mean(v);
    double s = 0;
    for (const double a : v) s += (a - m) * (a - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  };
  // White noise: held for the 10 steps of a sample, uncorrelated from one to the next.
  // Standard errors: of the mean 0.8 / sqrt(40000) = 0.004, of the sd 0.8 / sqrt(80000).
  EXPECT_NEAR(Mean(h_samples), 0, 4 * 0.004);
  EXPECT_NEAR(sd(h_samples), 0.8, 4 * 0.8 / std::sqrt(80000.0));
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(h[k], h[0]);
  EXPECT_NE(h[10], h[9]);
  EXPECT_NEAR(Autocorrelation(h_samples, 1), 0, 4 / std::sqrt(40000.0));
  // Gauss-Markov: variance sigma^2, autocorrelation e^(-lag/tau). With 2,000 time constants
  // the sd's relative standard error is about sqrt(tau / T) = 2.2 %, the correlation's at one
  // tau about 3 %.
  EXPECT_NEAR(sd(vx), 0.4, 0.4 * 4 * std::sqrt(2 / 4000.0));
  for (const double lag_s : {0.5, 2.0, 4.0}) {
    EXPECT_NEAR(Autocorrelation(vx, static_cast<std::size_t>(lag_s / dt)), std::exp(-lag_s / 2),
                0.07)
        << lag_s;
  }
  // All three at once: bias, plus the independent noise and drift's variances.
  EXPECT_NEAR(Mean(vz), -0.2, 0.01);
  EXPECT_NEAR(sd(vz), std::hypot(0.1, 0.05), 0.05 * std::hypot(0.1, 0.05));
}

TEST(Navigation, ADelayOfKStepsShiftsTheMeasurementByKSteps) {
  sim::SceneDef scene = LoadSceneNamed("run11-high50.toml");
  scene.navigation.delay_s = 0.07;  // 7 steps
  const sim::RunResult r = sim::RunScene(Model(), scene);
  ASSERT_TRUE(r.passed_stop_x);
  for (std::size_t i = 7; i < r.log.size(); ++i) {
    ASSERT_EQ(r.log[i].x_nav_m, r.log[i - 7].x_m) << i;
    ASSERT_EQ(r.log[i].h_nav_m, r.log[i - 7].h_m);
    ASSERT_EQ(r.log[i].vz_nav_mps, r.log[i - 7].vz_mps);
  }
  // Before the start, the measurement is the first one.
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(r.log[i].x_nav_m, r.log[0].x_m);
  // The guidance flies on late information: the run differs, and stays close.
  const sim::RunResult now = sim::RunScene(Model(), LoadSceneNamed("run11-high50.toml"));
  EXPECT_NE(r.terminal.errors.dh_m, now.terminal.errors.dh_m);
  EXPECT_NEAR(r.terminal.errors.dh_m, now.terminal.errors.dh_m, 0.2);
}

TEST(Navigation, TheTerminalErrorsAreOfTheTrueStateNotTheMeasured) {
  sim::SceneDef scene = LoadSceneNamed("run10-nominal.toml");
  scene.navigation.h.bias = 2;  // the guidance holds the measured altitude on the path
  const sim::RunResult r = sim::RunScene(Model(), scene);
  ASSERT_TRUE(r.passed_stop_x);
  // It flies 2 m low, and the terminal error says so.
  EXPECT_NEAR(r.terminal.errors.dh_m, -2, 0.1);
  EXPECT_NEAR(r.log.back().h_nav_m - r.log.back().h_m, 2, 1e-9);
}

TEST(Disturbances, ThePointMassesFlyTheDisturbancesToo) {
  for (const plant::PlantModel model :
       {plant::PlantModel::kPointMass, plant::PlantModel::kPointMassLag}) {
    sim::SceneDef clean = LoadSceneNamed("run10-nominal.toml");
    clean.sim.model = model;
    sim::SceneDef low = clean;
    low.navigation.h.bias = 2;
    sim::SceneDef slow = clean;
    slow.navigation.vx.bias = 0.5;  // the FCS holds the measured V_x on the command
    sim::SceneDef turbulent = clean;
    turbulent.turbulence = Turbulent(3).turbulence;
    const sim::RunResult a = sim::RunScene(Model(), clean), b = sim::RunScene(Model(), low),
                         v = sim::RunScene(Model(), slow), c = sim::RunScene(Model(), turbulent);
    ASSERT_TRUE(a.passed_stop_x && b.passed_stop_x && v.passed_stop_x && c.passed_stop_x);
    EXPECT_NEAR(b.terminal.errors.dh_m, -2, 0.1);
    if (model == plant::PlantModel::kPointMass) {
      EXPECT_NEAR(v.log[500].vx_mps, v.log[499].vxc_mps - 0.5, 1e-9);
    }
    EXPECT_LT(v.log[500].vx_mps, a.log[500].vx_mps - 0.4);
    // The point mass flies its commands through the air: turbulence reaches it through
    // the trim look-up only, and its commands (on range and altitude) do not change.
    EXPECT_NE(c.fuel_burned_kg, a.fuel_burned_kg);
  }
}

TEST(Disturbances, NoisyNavigationLandsWithoutLiftingOffAgainOnEveryPlant) {
  // The FCS's collective at the contact rides on the sensor noise; lowered from there, it
  // once lifted the helicopter off again by metres. And an ideal point-mass loop closed on
  // a delayed velocity sensor fed back on itself.
  for (const plant::PlantModel model : {plant::PlantModel::kRigid, plant::PlantModel::kPointMass,
                                        plant::PlantModel::kPointMassLag}) {
    for (int seed = 1; seed <= 8; ++seed) {
      sim::SceneDef scene = LoadSceneNamed("nav-errors.toml");
      scene.sim.model = model;
      scene.navigation.seed = seed;
      const sim::RunResult r = sim::RunScene(Model(), scene, sim::WithoutLog());
      ASSERT_TRUE(r.touchdown) << seed;
      EXPECT_EQ(r.status, sim::RunStatus::kLanded) << seed << ": " << r.reason;
      EXPECT_LT(r.touchdown->max_bounce_m, 0.1) << seed;
    }
  }
}

TEST(Disturbances, BadDisturbanceKeysAreRefusedNamingTheKey) {
  EXPECT_NE(SceneErrorOf("[turbulence]\nmodel = \"dryden\"\n").find("needs its intensity"),
            std::string::npos);
  EXPECT_NE(
      SceneErrorOf("[turbulence]\nmodel = \"dryden\"\nintensity = \"moderate\"\nw20_mps = 3\n")
          .find("not both"),
      std::string::npos);
  EXPECT_NE(SceneErrorOf("[turbulence]\nseed = 1.5\n").find("'turbulence.seed' must be a whole"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[turbulence]\nintensity = \"rough\"\n").find("must be one of"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[[gust]]\namplitude_mps = 2\nlength_m = 50\n").find("'gust.1.start_t_s'"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[[gust]]\nstart_x_m = -2000\nduration_s = 5\namplitude_mps = 2\n")
                .find("needs length_m"),
            std::string::npos);
  EXPECT_NE(
      SceneErrorOf("[[gust]]\nstart_x_m = -2000\nlength_m = 50\n").find("'gust.1.amplitude_mps'"),
      std::string::npos);
  EXPECT_NE(
      SceneErrorOf("[[gust]]\nstart_x_m = -2000\nlength_m = 50\namplitude_mps = 2\nwhat = 1\n")
          .find("'gust.1.what' unknown key"),
      std::string::npos);
  EXPECT_NE(SceneErrorOf("[wind]\nprofile_h_m = [0, 100]\nprofile_wx_mps = [1, 2, 3]\n")
                .find("one value per altitude"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[wind]\nprofile_h_m = [0, 0]\n").find("must increase strictly"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[wind]\nprofile_wx_mps = [1]\n").find("needs profile_h_m"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[navigation]\ndelay_s = 0.015\n").find("whole number of steps"),
            std::string::npos);
  EXPECT_NE(SceneErrorOf("[navigation]\nnoise_hz = 500\n").find("at most 1 / dt_s"),
            std::string::npos);
  // A gust by --set: gust N of the file's, or one more.
  EXPECT_NE(SceneErrorOf("", {"gust.2.amplitude_mps=1"}).find("may name gust 1 to 1"),
            std::string::npos);
  const sim::SceneDef set =
      io::ParseScene("[[gust]]\nstart_x_m = -2000\nlength_m = 50\namplitude_mps = 2\n", "s.toml",
                     {"gust.1.amplitude_mps=3", "gust.2.start_t_s=10", "gust.2.duration_s=2",
                      "gust.2.amplitude_mps=-1", "gust.2.axis=z"});
  ASSERT_EQ(set.gusts.size(), 2u);
  EXPECT_EQ(set.gusts[0].amplitude_mps, 3);
  EXPECT_EQ(set.gusts[1].axis, sim::DiscreteGust::Axis::kZ);
  EXPECT_NE(SceneErrorOf("", {"gust.1.amplitude_mps=99"}).find("--set gust.1.amplitude_mps=99"),
            std::string::npos);
}

}  // namespace
}  // namespace vtol::test
