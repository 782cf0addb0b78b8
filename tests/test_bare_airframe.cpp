// The bare airframe is what the tables say. With the controls frozen at trim it stays in
// trim, and a small disturbance grows or decays as the eigenvalues of the tables' linear
// model predict. The linear model is built here from the tables and eqs. (20)-(25) written
// out afresh (not from aero/ or plant/), and its solution is compared with the ODE body.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "aero/near_trim.h"
#include "helpers.h"
#include "plant/rigid_body.h"

namespace vtol::test {
namespace {

using Vec4 = Eigen::Vector4d;  // (V_x, V_z, theta, q)

// The glide-slope condition, 25 m/s and 2.5 m/s descent: inside a grid cell in both
// speed and rate of descent, so the tables are smooth around it.
constexpr double kVx = 25, kVz = 2.5, kDt = 0.001;

struct FrozenControls {
  double de_cm, dc_cm;
};

// d/dt (V_x, V_z, theta, q) of the near-trim model with frozen controls, from first
// principles: body axes x forward, z down; theta nose-up; gravity +z.
Vec4 Derivative(const Vec4& s, const FrozenControls& c) {
  const auto& m = Model();
  const double g = m.aero_constants.gravity_mps2;
  const tables::TrimPoint o = m.trim.Lookup(s[0], s[1]).trim;
  const double th = s[2], q = s[3];
  const double u = s[0] * std::cos(th) - s[1] * std::sin(th);
  const double w = s[0] * std::sin(th) + s[1] * std::cos(th);
  const double uo = s[0] * std::cos(o.theta_o_rad) - s[1] * std::sin(o.theta_o_rad);
  const double wo = s[0] * std::sin(o.theta_o_rad) + s[1] * std::cos(o.theta_o_rad);
  const double du = u - uo, dw = w - wo, dde = c.de_cm - o.de_o_cm, ddc = c.dc_cm - o.dc_o_cm;
  auto lin = [&](const tables::Derivatives& d) {
    return d.u * du + d.w * dw + d.q * q + d.de * dde + d.dc * ddc;
  };
  const double ax_b = g * std::sin(o.theta_o_rad) + lin(o.x_per_m);  // reference mass
  const double az_b = -g * std::cos(o.theta_o_rad) + lin(o.z_per_m);
  Vec4 d;
  d[0] = ax_b * std::cos(th) + az_b * std::sin(th);
  d[1] = -ax_b * std::sin(th) + az_b * std::cos(th) + g;
  d[2] = q;
  d[3] = lin(o.m_per_iyy);
  return d;
}

Eigen::Matrix4d Jacobian(const Vec4& s0, const FrozenControls& c) {
  Eigen::Matrix4d a;
  for (int j = 0; j < 4; ++j) {
    const double h = 1e-6;
    Vec4 plus = s0, minus = s0;
    plus[j] += h;
    minus[j] -= h;
    a.col(j) = (Derivative(plus, c) - Derivative(minus, c)) / (2 * h);
  }
  return a;
}

struct AirframeRun {
  std::vector<Vec4> states;  // every step
};

// The ODE body with the near-trim loads and frozen controls, no fuel burn.
AirframeRun FlyFrozen(const Vec4& start, const FrozenControls& c, double seconds) {
  const auto& m = Model();
  const double mass = m.aero_constants.reference_mass_kg;
  plant::RigidBodyPlant body(m.vehicle.mass_kg, m.vehicle.iyy_kgm2, m.aero_constants.gravity_mps2);
  plant::PlantState state = body.Start({0, -250, start[0], start[1], start[2], start[3]});
  AirframeRun run;
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i <= steps; ++i) {
    const plant::Kinematics k = plant::RigidBodyKinematics(state.body);
    run.states.push_back({k.vx_mps, k.vz_mps, k.theta_rad, k.q_radps});
    const aero::EarthVector v{k.vx_mps, k.vz_mps};
    const auto loads = aero::ComputeNearTrimLoads(
        m.trim, m.aero_constants, {v, v, k.theta_rad, k.q_radps, c.de_cm, c.dc_cm, mass});
    body.Step(loads.force_N, loads.moment_Nm, mass, kDt, state);
  }
  return run;
}

TEST(BareAirframe, FrozenAtTrimControlsItStaysInTrim) {
  const tables::TrimPoint o = Model().trim.Lookup(kVx, kVz).trim;
  const Vec4 trim{kVx, kVz, o.theta_o_rad, 0};
  const AirframeRun run = FlyFrozen(trim, {o.de_o_cm, o.dc_o_cm}, 60);
  double worst = 0;
  for (const Vec4& s : run.states) worst = std::max(worst, (s - trim).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-9);
}

TEST(BareAirframe, DisturbanceEvolvesAsTheLinearModelsEigenvaluesPredict) {
  const tables::TrimPoint o = Model().trim.Lookup(kVx, kVz).trim;
  const FrozenControls c{o.de_o_cm, o.dc_o_cm};
  const Vec4 trim{kVx, kVz, o.theta_o_rad, 0};
  const Eigen::Matrix4d a = Jacobian(trim, c);
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(a);
  const Eigen::Vector4cd lambda = eig.eigenvalues();
  const Eigen::Matrix4cd v = eig.eigenvectors();
  const Eigen::Matrix4cd v_inv = v.inverse();

  const Vec4 disturbance{0.0, 0.0, 1e-4, 0.0};  // 0.006 degree nose-up
  const double seconds = 8;
  const AirframeRun run = FlyFrozen(trim + disturbance, c, seconds);

  // x(t) = V exp(Lambda t) V^-1 x0.
  auto linear = [&](double t) {
    Eigen::Vector4cd modal = v_inv * disturbance.cast<std::complex<double>>();
    for (int i = 0; i < 4; ++i) modal[i] *= std::exp(lambda[i] * t);
    return Vec4((v * modal).real());
  };
  Vec4 scale = Vec4::Zero();
  for (std::size_t i = 0; i < run.states.size(); ++i) {
    scale = scale.cwiseMax(linear(static_cast<double>(i) * kDt).cwiseAbs());
  }
  Vec4 worst = Vec4::Zero();
  for (std::size_t i = 0; i < run.states.size(); ++i) {
    const Vec4 err = (run.states[i] - trim) - linear(static_cast<double>(i) * kDt);
    worst = worst.cwiseMax(err.cwiseAbs().cwiseQuotient(scale));
  }
  for (int j = 0; j < 4; ++j) {
    EXPECT_LT(worst[j], 0.02) << "state " << j << " departs from the linear solution by "
                              << worst[j] * 100 << "% of its range; eigenvalues "
                              << lambda.transpose();
  }
  // The size of the disturbance grows (or shrinks) over the last 10 s by the factor the
  // eigenvalues give.
  const double grown =
      (run.states.back() - trim).norm() / (run.states[run.states.size() / 2] - trim).norm();
  const double predicted = linear(seconds).norm() / linear(seconds / 2).norm();
  EXPECT_NEAR(grown / predicted, 1, 0.02) << "eigenvalues " << lambda.transpose();
  RecordProperty("worst_relative_departure", testing::PrintToString(worst.maxCoeff()));
  RecordProperty("growth_ratio", testing::PrintToString(grown / predicted));
}

}  // namespace
}  // namespace vtol::test
