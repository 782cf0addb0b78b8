#include "analysis/operating_point.h"

#include <algorithm>
#include <cmath>

#include "fcs/control_law.h"

namespace vtol::analysis {

sim::SceneDef StillAirScene(const sim::SceneDef& scene, std::vector<std::string>* left_out) {
  sim::SceneDef s = scene;
  auto drop = [&](bool set, const char* what) {
    if (set && left_out) left_out->push_back(what);
  };
  const sim::WindModel& w = scene.wind;
  drop(w.wx_mps != 0 || w.wz_mps != 0 || w.wx_shear_per_s != 0 || !w.profile.h_m.empty(),
       "the steady wind ([wind])");
  drop(!scene.gusts.empty(), "the gusts ([[gust]])");
  drop(scene.turbulence.On(), "the turbulence ([turbulence])");
  drop(scene.navigation.On(), "the navigation errors ([navigation])");
  drop(scene.initial.mass_factor != 1,
       "the initial mass (initial.mass_factor): the tables' is used");
  drop(scene.sim.model != plant::PlantModel::kRigid,
       "the point-mass model (sim.model): the rigid body is linearized");
  s.wind = {};
  s.gusts.clear();
  s.turbulence = {};
  s.navigation = {};
  s.initial = {};
  s.sim.model = plant::PlantModel::kRigid;
  return s;
}

OperatingPoint TrimAt(const sim::SimModel& model, double x_m, double z_m, double vx_mps,
                      double vz_mps) {
  OperatingPoint p;
  p.trim = model.trim.Lookup(vx_mps, vz_mps);
  p.kin = {x_m, z_m, vx_mps, vz_mps, p.trim.trim.theta_o_rad, 0};
  p.state.fcs = fcs::TrimFcsState(model.gains, p.trim.trim, z_m);
  p.state.mass_kg = model.vehicle.mass_kg;
  auto on = [](const std::vector<double>& breakpoints, double v) {
    return std::any_of(breakpoints.begin(), breakpoints.end(),
                       [v](double b) { return std::abs(v - b) < 1e-9; });
  };
  p.on_speed_breakpoint = on(model.trim.speeds_mps(), vx_mps);
  p.on_descent_breakpoint = on(model.trim.descent_rates_mps(), vz_mps);
  return p;
}

OperatingPoint NominalAt(const sim::SimModel& model, const guidance::GuidanceModel& guidance,
                         double x_m) {
  const guidance::GuidancePoint n = guidance.approach.At(x_m);
  OperatingPoint p = TrimAt(model, x_m, n.zn_m, n.vxcn_mps, n.vzcn_mps);
  p.nominal_x_m = x_m;
  return p;
}

guidance::GuidanceModel HeldCommands(const OperatingPoint& p) {
  const plant::Kinematics& k = p.kin;
  return {guidance::GuidanceSchedule::FromPoints({{k.x_m, k.z_m, k.vx_mps, k.vz_mps, 0, 0}},
                                                 "the held commands"),
          std::nullopt, guidance::NominalTrajectory{}};
}

}  // namespace vtol::analysis
