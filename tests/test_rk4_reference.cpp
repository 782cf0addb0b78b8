// The ODE plant against an independent integration: the same guidance, FCS and aero laws
// flown with a plain fourth-order Runge-Kutta and the planar rigid-body equations written
// out here, in the report's frame. Agreement proves the plant's frames, signs and units.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "helpers.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace vtol::test {
namespace {

// x, z, V_x, V_z, theta, q, the three FCS integrators, mass.
using Y = std::array<double, 10>;

// The laws at y: the simulation's own state with the RK4's values of what it integrates.
Y Derivative(const sim::SimModel& model, const sim::SceneDef& scene, const sim::Simulation& sim,
             const Y& y) {
  const plant::Kinematics k{y[0], y[1], y[2], y[3], y[4], y[5]};
  sim::SimState st = sim.state();
  st.fcs = {y[6], y[7], y[8]};
  st.mass_kg = y[9];
  const sim::StepSignals s = sim::EvaluateSignals(model, scene, sim.guidance(), k, st);
  const double m = y[9], th = y[4];
  const double fx = s.loads.force_N.x, fz = s.loads.force_N.z;  // body x fwd, z down
  const double g = model.aero_constants.gravity_mps2;
  return {y[2],
          y[3],
          (fx * std::cos(th) + fz * std::sin(th)) / m,
          (-fx * std::sin(th) + fz * std::cos(th)) / m + g,
          y[5],
          s.loads.moment_Nm / model.vehicle.iyy_kgm2,
          s.controls.rate.vx_err_int_m,
          s.controls.rate.theta_err_int_rad_s,
          s.controls.rate.vzc_int_m,
          -s.loads.lookup.trim.fuel_flow_kgps};
}

Y Add(const Y& a, const Y& b, double h) {
  Y r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + h * b[i];
  return r;
}

struct Worst {
  double altitude_m = 0, velocity_mps = 0;
};

Worst CompareWithRk4(const sim::SceneDef& scene) {
  const sim::SimModel& model = Model();
  const sim::RunResult ode = sim::RunScene(model, scene);
  EXPECT_EQ(ode.status, sim::RunStatus::kReachedStop);
  const sim::Simulation start(model, scene);  // the run's initial state, not stepped
  const plant::Kinematics k0 = start.kinematics();
  const sim::SimState& s0 = start.state();
  Y y{k0.x_m,           k0.z_m,     k0.vx_mps,           k0.vz_mps,
      k0.theta_rad,     k0.q_radps, s0.fcs.vx_err_int_m, s0.fcs.theta_err_int_rad_s,
      s0.fcs.vzc_int_m, s0.mass_kg};
  const double h = scene.sim.dt_s;
  Worst worst;
  for (const sim::LogRow& row : ode.log) {  // the ODE log is on the same time grid
    worst.altitude_m = std::max(worst.altitude_m, std::abs(-y[1] - row.h_m));
    worst.velocity_mps =
        std::max({worst.velocity_mps, std::abs(y[2] - row.vx_mps), std::abs(y[3] - row.vz_mps)});
    const Y k1 = Derivative(model, scene, start, y);
    const Y k2 = Derivative(model, scene, start, Add(y, k1, h / 2));
    const Y k3 = Derivative(model, scene, start, Add(y, k2, h / 2));
    const Y k4 = Derivative(model, scene, start, Add(y, k3, h));
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return worst;
}

TEST(OdeAgainstRk4, NominalRunAgrees) {
  const Worst w = CompareWithRk4(LoadSceneNamed("run10-nominal.toml"));
  EXPECT_LT(w.altitude_m, 0.5);
  EXPECT_LT(w.velocity_mps, 0.05);
}

TEST(OdeAgainstRk4, OffNominalStartAgrees) {
  const Worst w = CompareWithRk4(LoadSceneNamed("run11-high50.toml"));
  EXPECT_LT(w.altitude_m, 0.5);
  EXPECT_LT(w.velocity_mps, 0.05);
}

TEST(OdeAgainstRk4, SaturatedUpdraftRunAgrees) {
  const Worst w = CompareWithRk4(LoadSceneNamed("run24-updraft5.toml"));
  EXPECT_LT(w.altitude_m, 0.5);
  EXPECT_LT(w.velocity_mps, 0.05);
}

}  // namespace
}  // namespace vtol::test
