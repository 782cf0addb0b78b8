// The linearization (src/analysis/) against independent truth: the rates it differentiates
// are what one simulation step advances by; the bare airframe's state matrix is the one
// assembled here by hand from the tables' derivatives and trim values; the closed loop's
// eigenvalues are what the nonlinear simulation does with a small perturbation; and the
// margins of loops whose margins are known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/linearization.h"
#include "base/units.h"
#include "helpers.h"
#include "plant/rigid_body.h"
#include "sim/flight_rates.h"
#include "sim/guidance_setup.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

using analysis::Control;
using analysis::StateVar;
using Complex = std::complex<double>;

sim::SceneDef StillAir() {
  return analysis::StillAirScene(LoadSceneNamed("run10-nominal.toml"), nullptr);
}

// The eigenvalues of `a`, sorted by real part, then imaginary part.
std::vector<Complex> SortedEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd e = a.eigenvalues();
  std::vector<Complex> v(e.begin(), e.end());
  std::sort(v.begin(), v.end(), [](const Complex& x, const Complex& y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return v;
}

// ---- The rates are what a step advances by ----------------------------------------------

// One Simulation::Step from a state off trim: ODE's semi-implicit Euler advances the
// velocities and the pitch rate by dt times the rates at the step's start, the FCS's
// explicit Euler its integrators, and the position and attitude by dt times the new
// velocities (the attitude to second order: ODE turns its quaternion by q dt).
TEST(FlightRates, OneSimulationStepAdvancesByThem) {
  const sim::SimModel& model = Model();
  const sim::SceneDef scene = StillAir();
  const sim::Simulation start(model, scene);
  sim::SimState state = start.state();
  plant::Kinematics kin = start.kinematics();
  kin.vx_mps += 0.7;
  kin.vz_mps -= 0.4;
  kin.theta_rad += 0.01;
  kin.q_radps = 0.02;
  state.plant.body = plant::RigidBodyStateAt(kin);
  state.fcs.vzc_int_m += 0.3;
  state.mass_kg *= 1.05;  // the force scaled off ODE's workspace mass

  const sim::FlightRates r = sim::ComputeFlightRates(model, scene, start.guidance(), kin, state);
  sim::Simulation sim(model, scene, state);
  ASSERT_TRUE(sim.Step());
  const plant::Kinematics k1 = sim.kinematics();
  const fcs::FcsState& f1 = sim.state().fcs;
  const double dt = scene.sim.dt_s;
  EXPECT_NEAR((k1.vx_mps - kin.vx_mps) / dt, r.kin.vx_mps, 1e-9);
  EXPECT_NEAR((k1.vz_mps - kin.vz_mps) / dt, r.kin.vz_mps, 1e-9);
  EXPECT_NEAR((k1.q_radps - kin.q_radps) / dt, r.kin.q_radps, 1e-10);
  EXPECT_NEAR((k1.x_m - kin.x_m) / dt, k1.vx_mps, 1e-8);
  EXPECT_NEAR((k1.z_m - kin.z_m) / dt, k1.vz_mps, 1e-8);
  EXPECT_NEAR((k1.theta_rad - kin.theta_rad) / dt, k1.q_radps,
              std::pow(k1.q_radps * dt, 2) + 1e-10);
  EXPECT_NEAR((f1.vx_err_int_m - state.fcs.vx_err_int_m) / dt, r.fcs.vx_err_int_m, 1e-9);
  EXPECT_NEAR((f1.theta_err_int_rad_s - state.fcs.theta_err_int_rad_s) / dt,
              r.fcs.theta_err_int_rad_s, 1e-9);
  EXPECT_NEAR((f1.vzc_int_m - state.fcs.vzc_int_m) / dt, r.fcs.vzc_int_m, 1e-9);
  // Off trim, so these are not trivially zero.
  EXPECT_GT(std::abs(r.kin.vx_mps) + std::abs(r.kin.vz_mps), 0.05);
  EXPECT_GT(std::abs(r.kin.q_radps), 1e-3);
}

// ---- The bare airframe against the tables -----------------------------------------------

// The slope of a trim value along V_x (axis 0) or V_z (axis 1) at (vx, vz), as the tables'
// bilinear interpolation has it: linear within a cell, so a one-sided difference inside it
// is exact; on a breakpoint, the mean of the two sides (what a central difference of any
// size below the cell's gives, docs/MODEL.md).
double TrimSlope(double tables::TrimPoint::*field, double vx, double vz, int axis) {
  const double h = 1e-3;
  auto at = [&](double d) {
    return Model().trim.Lookup(vx + (axis == 0 ? d : 0), vz + (axis == 1 ? d : 0)).trim.*field;
  };
  return ((at(h) - at(0)) / h + (at(0) - at(-h)) / h) / 2;
}

// The state matrix of the bare airframe in the states (V_x, V_z, theta, q), assembled by
// hand from Tables B-II..B-IV: eqs. (20)-(25) linearized about the trim, as the report
// defines them (docs/MODEL.md, "eqs. 24-25"). U, W and the trim's U_o, W_o are resolved
// from the same velocity, so Delta U = W_o (theta_o - theta), Delta W = U_o (theta - theta_o)
// to first order: the derivatives X_u ... M_w act on the attitude, and a change of speed
// acts through the trim looked up at the new speed. Per unit V_x or V_z (axis k), on body
// axes per unit mass:
//   g (cos, sin)(theta_o) d theta_o/dk            (the trim force turns with theta_o)
//   + X (W_o d theta_o, -U_o d theta_o, 0, -d de_o, -d dc_o)/dk   (its perturbations)
// and per unit theta: the force vector turned, (-g, 0) on earth axes, plus X (-W_o, U_o);
// per unit q: X_q. Moments alike with M, forces carried to earth axes by theta_o.
Eigen::Matrix4d TablesStateMatrix(double vx, double vz) {
  const sim::SimModel& m = Model();
  const double g = m.aero_constants.gravity_mps2;
  const tables::TrimPoint o = m.trim.Lookup(vx, vz).trim;
  const double th = o.theta_o_rad;
  const double uo = vx * std::cos(th) - vz * std::sin(th);
  const double wo = vx * std::sin(th) + vz * std::cos(th);
  const tables::Derivatives &x = o.x_per_m, &z = o.z_per_m, &mm = o.m_per_iyy;

  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();  // columns (V_x, V_z, theta, q)
  auto set_column = [&](int col, double fx_body, double fz_body, double moment) {
    const aero::EarthVector f = aero::ToEarthAxes({fx_body, fz_body}, th);
    a(0, col) += f.x;
    a(1, col) += f.z;
    a(3, col) += moment;
  };
  for (int axis = 0; axis < 2; ++axis) {
    const double dth = TrimSlope(&tables::TrimPoint::theta_o_rad, vx, vz, axis);
    const double dde = TrimSlope(&tables::TrimPoint::de_o_cm, vx, vz, axis);
    const double ddc = TrimSlope(&tables::TrimPoint::dc_o_cm, vx, vz, axis);
    auto along = [&](const tables::Derivatives& d) {
      return d.u * wo * dth - d.w * uo * dth - d.de * dde - d.dc * ddc;
    };
    set_column(axis, g * std::cos(th) * dth + along(x), g * std::sin(th) * dth + along(z),
               along(mm));
  }
  auto attitude = [&](const tables::Derivatives& d) { return -d.u * wo + d.w * uo; };
  set_column(2, attitude(x), attitude(z), attitude(mm));
  a(0, 2) -= g;
  set_column(3, x.q, z.q, mm.q);
  a(2, 3) = 1;
  return a;
}

struct TrimCase {
  const char* name;
  double kts, descent_fpm;
};

void PrintTo(const TrimCase& c, std::ostream* os) {
  *os << c.name;
}

class AirframeAgainstTables : public testing::TestWithParam<TrimCase> {};

TEST_P(AirframeAgainstTables, EigenvaluesMatchTheMatrixAssembledFromTheTables) {
  const TrimCase& c = GetParam();
  const double vx = c.kts * units::kMpsPerKnot, vz = c.descent_fpm * units::kMpsPerFpm;
  const sim::SceneDef scene = StillAir();
  const analysis::OperatingPoint p = analysis::TrimAt(Model(), -3500, -250, vx, vz);
  const guidance::GuidanceModel held = analysis::HeldCommands(p);
  const analysis::LinearModel lin = analysis::Linearize(
      {Model(), scene, held}, p, analysis::kAirframeStates, {Control::kDe, Control::kDc});

  const std::vector<Complex> ours = SortedEigenvalues(lin.a);
  const std::vector<Complex> tables = SortedEigenvalues(TablesStateMatrix(vx, vz));
  ASSERT_EQ(ours.size(), tables.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_LE(std::abs(ours[i] - tables[i]), 1e-6 * std::abs(tables[i]))
        << c.name << ": eigenvalue " << i << " linearized " << ours[i] << ", from the tables "
        << tables[i];
  }
  // The control columns are the tables' control derivatives, carried to earth axes.
  const tables::TrimPoint o = Model().trim.Lookup(vx, vz).trim;
  const aero::EarthVector de = aero::ToEarthAxes({o.x_per_m.de, o.z_per_m.de}, o.theta_o_rad);
  const aero::EarthVector dc = aero::ToEarthAxes({o.x_per_m.dc, o.z_per_m.dc}, o.theta_o_rad);
  Eigen::Matrix<double, 4, 2> b;
  b << de.x, dc.x, de.z, dc.z, 0, 0, o.m_per_iyy.de, o.m_per_iyy.dc;
  EXPECT_LE((lin.b - b).cwiseAbs().maxCoeff(), 1e-6 * b.cwiseAbs().maxCoeff()) << lin.b;
}

INSTANTIATE_TEST_SUITE_P(TrimPoints, AirframeAgainstTables,
                         testing::Values(TrimCase{"near hover, 5 kts level", 5, 0},
                                         TrimCase{"40 kts level", 40, 0},
                                         TrimCase{"60 kts descending 1000 ft/min", 60, 1000}),
                         [](const testing::TestParamInfo<TrimCase>& p) {
                           return std::to_string(static_cast<int>(p.param.kts)) + "kts_" +
                                  std::to_string(static_cast<int>(p.param.descent_fpm)) + "fpm";
                         });

// ---- The closed loop against the nonlinear simulation ----------------------------------

// Prony's method on samples y_k of one mode at spacing h: a real mode obeys
// y_{k+1} = a y_k, an oscillation y_{k+1} = a1 y_k + a2 y_{k-1}; the coefficients by least
// squares and the root z of the characteristic polynomial give lambda = ln(z) / h.
Complex PronyEigenvalue(const std::vector<double>& y, double h, bool oscillatory) {
  const int order = oscillatory ? 2 : 1;
  const auto rows = static_cast<Eigen::Index>(y.size()) - order;
  Eigen::MatrixXd m(rows, order);
  Eigen::VectorXd next(rows);
  for (Eigen::Index k = 0; k < rows; ++k) {
    for (int j = 0; j < order; ++j) m(k, j) = y[static_cast<std::size_t>(k + order - 1 - j)];
    next[k] = y[static_cast<std::size_t>(k + order)];
  }
  const Eigen::VectorXd a = m.colPivHouseholderQr().solve(next);
  if (!oscillatory) return std::log(a[0]) / h;
  const Complex z = (a[0] + std::sqrt(Complex(a[0] * a[0] + 4 * a[1]))) / 2.0;
  return std::log(z) / h;
}

// The nonlinear simulation, guidance held (a constant command), from its trim start
// displaced along one mode's eigenvector, against the undisplaced run: the difference of one
// state is sampled, and Prony's method measures the mode's eigenvalue from it.
struct MeasuredMode {
  Complex linearized, measured;
};

MeasuredMode FlyMode(double vx_mps, double vz_mps, const std::string& mode_name, StateVar measured,
                     double size, double seconds) {
  const sim::SimModel model = ModelWithConstantCommand(vx_mps, vz_mps, -250);
  sim::SceneDef scene = StillAir();
  // A finer step than the scene's: the step's first-order integration shifts an eigenvalue
  // by about |lambda|^2 dt / 2 (0.3 % of the fastest mode here at dt = 0.001 s).
  scene.sim.dt_s = 0.001;
  const sim::Simulation reference_start(model, scene);
  const analysis::OperatingPoint point{reference_start.kinematics(), reference_start.state(),
                                       model.trim.Lookup(vx_mps, vz_mps), std::nullopt};
  const analysis::LinearModel lin = analysis::Linearize({model, scene, reference_start.guidance()},
                                                        point, analysis::kFcsLoopStates, {});
  const std::vector<analysis::Mode> modes = analysis::ComputeModes(lin);
  const auto mode = std::find_if(modes.begin(), modes.end(),
                                 [&](const analysis::Mode& m) { return m.name == mode_name; });
  EXPECT_NE(mode, modes.end()) << "no mode named " << mode_name;
  if (mode == modes.end()) return {};

  // The eigenvector's real part, scaled to `size` of the measured state.
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(lin.a);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
    if (std::abs(eig.eigenvalues()[i] - mode->eigenvalue) <
        std::abs(eig.eigenvalues()[k] - mode->eigenvalue)) {
      k = i;
    }
  }
  const Eigen::VectorXd v = eig.eigenvectors().col(k).real();
  const auto index = static_cast<Eigen::Index>(
      std::find(lin.states.begin(), lin.states.end(), measured) - lin.states.begin());
  analysis::FullState x = analysis::Pack(point.kin, point.state.fcs);
  for (std::size_t i = 0; i < lin.states.size(); ++i) {
    analysis::At(x, lin.states[i]) += size * v[static_cast<Eigen::Index>(i)] / std::abs(v[index]);
  }
  sim::SimState displaced = point.state;
  plant::Kinematics kin;
  analysis::Unpack(x, kin, displaced.fcs);
  displaced.plant.body = plant::RigidBodyStateAt(kin);

  sim::Simulation reference(model, scene), flown(model, scene, displaced);
  const int every = 50;  // samples every 0.05 s
  std::vector<double> dy;
  const int steps = static_cast<int>(std::lround(seconds / scene.sim.dt_s));
  for (int i = 0; i <= steps; ++i) {
    if (i % every == 0) {
      const auto of = [&](const sim::Simulation& s) {
        return analysis::At(analysis::Pack(s.kinematics(), s.state().fcs), measured);
      };
      dy.push_back(of(flown) - of(reference));
    }
    EXPECT_TRUE(reference.Step() && flown.Step());
  }
  return {mode->eigenvalue, PronyEigenvalue(dy, every * scene.sim.dt_s, mode->oscillatory())};
}

// On the glide (25 m/s, 2.5 m/s descending), inside a grid cell in both speed and rate of
// descent, where the model is smooth. The tolerance: V_x moved by 0.01 m/s, so that what is
// not linear in the model (the bilinear tables across a 10 m/s cell, the trigonometry of
// theta) is a part in 10^3 or less, plus the step's integration error, |lambda| dt / 2
// relative (6e-5 for the slowest mode, 1.2e-3 for the heave oscillation).
// The measured eigenvalue within `tolerance` of the linearized one, relative to its size.
void ExpectMeasured(const MeasuredMode& m, double tolerance) {
  EXPECT_LE(std::abs(m.measured - m.linearized), tolerance * std::abs(m.linearized))
      << "measured " << m.measured << ", linearized " << m.linearized;
  testing::Test::RecordProperty("linearized", testing::PrintToString(m.linearized));
  testing::Test::RecordProperty("measured", testing::PrintToString(m.measured));
}

TEST(ClosedLoopAgainstSimulation, SlowestModeDecaysAtItsEigenvalue) {
  ExpectMeasured(
      FlyMode(25, 2.5, "V_x integrator subsidence (with speed)", StateVar::kVx, 0.01, 30), 1.5e-3);
}

TEST(ClosedLoopAgainstSimulation, HeaveOscillationDecaysAndOscillatesAtItsEigenvalue) {
  ExpectMeasured(FlyMode(25, 2.5, "heave oscillation (with pitch)", StateVar::kVz, 0.01, 4),
                 2.5e-3);
}

// At the approach's start, level, on the tables' breakpoint of 0 ft/min: the linearization
// takes the mean of the trim values' slopes either side, and this mode's eigenvalue from
// either side alone lies up to 0.14 % from the mean (docs/MODEL.md), which the tolerance adds.
TEST(ClosedLoopAgainstSimulation, SlowestModeAtTheApproachStart) {
  ExpectMeasured(FlyMode(25, 0, "V_x integrator subsidence (with speed)", StateVar::kVx, 0.01, 30),
                 3e-3);
}

// ---- The margins of loops known in closed form ------------------------------------------

// A broken loop whose return ratio is L(s) = k / (s + a)^n (n first-order lags in a row; an
// unstable one for a < 0). The model's output is the FCS's value y = G u of its input, and
// closing u = y leaves 1 - G: L = -G (analysis/loop_margins.h), so the output is -k x_n.
analysis::LinearModel LagsInARow(int n, double a, double k) {
  analysis::LinearModel m;
  m.a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    m.a(i, i) = -a;
    if (i > 0) m.a(i, i - 1) = 1;
  }
  m.b = Eigen::MatrixXd::Zero(n, 1);
  m.b(0, 0) = 1;
  m.c = Eigen::MatrixXd::Zero(1, n);
  m.c(0, n - 1) = -k;
  m.d = Eigen::MatrixXd::Zero(1, 1);
  return m;
}

double Degrees(double rad) {
  return rad * 180 / std::numbers::pi;
}

TEST(LoopMargins, ThreeLagsHaveTheirClosedFormMargins) {
  // L = k / (s + a)^3: arg L = -180 deg where each lag gives 60, w = a sqrt(3), and there
  // |L| = k / (2a)^3; |L| = 1 at w = sqrt(k^(2/3) - a^2).
  const double a = 1.0, k = 4.0;
  const analysis::LoopMargins m = analysis::ComputeMargins(LagsInARow(3, a, k), 1e-3, 1e2);
  ASSERT_TRUE(m.gain_margin() && m.phase_margin());
  EXPECT_NEAR(m.gain_margin()->w_radps, a * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(m.gain_margin()->margin, 20 * std::log10(8 * a * a * a / k), 1e-9);
  const double wc = std::sqrt(std::pow(k, 2.0 / 3.0) - a * a);
  EXPECT_NEAR(m.phase_margin()->w_radps, wc, 1e-9);
  EXPECT_NEAR(m.phase_margin()->margin, 180 - 3 * Degrees(std::atan(wc / a)), 1e-7);
  EXPECT_EQ(m.unstable_open_loop_poles, 0);
}

TEST(LoopMargins, OneLagHasNoPhaseCrossover) {
  // L = k / (s + a): the phase never reaches -90 deg; |L| = 1 at w = sqrt(k^2 - a^2).
  const double a = 1.0, k = 2.0;
  const analysis::LoopMargins m = analysis::ComputeMargins(LagsInARow(1, a, k), 1e-3, 1e2);
  EXPECT_FALSE(m.gain_margin());
  ASSERT_TRUE(m.phase_margin());
  EXPECT_NEAR(m.phase_margin()->w_radps, std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(m.phase_margin()->margin, 180 - Degrees(std::atan(std::sqrt(3.0))), 1e-7);
}

TEST(LoopMargins, AnUnstableOpenLoopHasAGainReductionMargin) {
  // L = k / (s - a), closed-loop pole a - k < 0: stable for k > a only, so the gain may
  // drop by k / a (at w = 0, where L = -k / a) before the loop is unstable; |L| = 1 at
  // w = sqrt(k^2 - a^2), where arg L = -(180 deg - atan(w / a)).
  const double a = 1.0, k = 3.0;
  const analysis::LoopMargins m = analysis::ComputeMargins(LagsInARow(1, -a, k), 1e-3, 1e2);
  EXPECT_EQ(m.unstable_open_loop_poles, 1);
  ASSERT_TRUE(m.gain_margin() && m.phase_margin());
  EXPECT_EQ(m.gain_margin()->w_radps, 0);
  EXPECT_NEAR(m.gain_margin()->margin, -20 * std::log10(k / a), 1e-9);
  const double wc = std::sqrt(k * k - a * a);
  EXPECT_NEAR(m.phase_margin()->w_radps, wc, 1e-9);
  EXPECT_NEAR(m.phase_margin()->margin, Degrees(std::atan(wc / a)), 1e-7);
}

TEST(LoopMargins, FrequencyResponseIsTheReturnRatio) {
  // k / (s + a)^3 at w = a: |L| = k / (a sqrt 2)^3, arg L = -135 deg.
  const analysis::FrequencyResponse r =
      analysis::ComputeFrequencyResponse(LagsInARow(3, 1.0, 4.0), 0.1, 10, 3);
  ASSERT_EQ(r.w_radps.size(), 3u);
  EXPECT_NEAR(r.w_radps[1], 1.0, 1e-12);
  EXPECT_NEAR(r.magnitude_db[1], 20 * std::log10(4.0 / std::pow(std::sqrt(2.0), 3)), 1e-9);
  EXPECT_NEAR(r.phase_deg[1], -135, 1e-9);
  EXPECT_NEAR(r.phase_deg[2], -3 * Degrees(std::atan(10.0)), 1e-9);  // unwrapped past -180
}

}  // namespace
}  // namespace vtol::test
