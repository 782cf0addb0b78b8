#include "sim/run.h"

#include "sim/simulation.h"
#include "tables/units.h"

namespace vtol::sim {
namespace {

LogRow MakeRow(const SimState& state, const StepSignals& s) {
  using units::kDegPerRad;
  return {state.t_s,
          s.kin.x_m,
          s.kin.z_m,
          -s.kin.z_m,
          s.kin.vx_mps,
          s.kin.vz_mps,
          s.kin.theta_rad * kDegPerRad,
          s.kin.q_radps * kDegPerRad,
          s.controls.de_cm,
          s.controls.dc_cm,
          state.mass_kg,
          s.command.vxc_mps,
          s.command.vzc_mps,
          s.nominal.zn_m,
          -s.nominal.zn_m,
          s.v_air_mps.x,
          s.v_air_mps.z};
}

void AccumulateLimits(const fcs::FcsOutput& c, const fcs::ControlLimits& lim, double dt,
                      LimitTimes& t) {
  if (c.dc_unsaturated_cm <= lim.dc_min_cm) t.collective_min_s += dt;
  if (c.dc_unsaturated_cm >= lim.dc_max_cm) t.collective_max_s += dt;
  if (c.de_unsaturated_cm <= lim.de_min_cm) t.longitudinal_min_s += dt;
  if (c.de_unsaturated_cm >= lim.de_max_cm) t.longitudinal_max_s += dt;
}

// The instant x crossed stop_x between rows a and b, interpolated linearly in x.
TerminalState Interpolate(const LogRow& a, const LogRow& b, double stop_x_m,
                          const guidance::GuidancePoint& nominal) {
  const double f = (stop_x_m - a.x_m) / (b.x_m - a.x_m);
  auto at = [f](double va, double vb) { return va + (vb - va) * f; };
  TerminalState t;
  t.t_s = at(a.t_s, b.t_s);
  t.x_m = stop_x_m;
  t.h_m = at(a.h_m, b.h_m);
  t.vx_mps = at(a.vx_mps, b.vx_mps);
  t.vz_mps = at(a.vz_mps, b.vz_mps);
  t.errors = {t.h_m + nominal.zn_m, t.vx_mps - nominal.vxcn_mps, t.vz_mps - nominal.vzcn_mps};
  return t;
}

}  // namespace

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kReachedStop:
      return "reached-stop";
    case RunStatus::kNonFinite:
      return "non-finite";
    case RunStatus::kTimeout:
      return "timeout";
  }
  return "?";
}

RunResult RunScene(const SimModel& model, const SceneDef& scene) {
  const double dt = scene.sim.dt_s;
  const double stop_x = scene.sim.stop_x_m;
  Simulation sim(model, scene);
  RunResult r;
  r.log.reserve(static_cast<std::size_t>(scene.sim.max_time_s / dt * 0.25));
  r.log.push_back(MakeRow(sim.state(), sim.signals()));
  while (true) {
    if (sim.state().t_s >= scene.sim.max_time_s) {
      r.status = RunStatus::kTimeout;
      r.reason = "did not reach x = " + std::to_string(stop_x) + " m within " +
                 std::to_string(scene.sim.max_time_s) + " s";
      break;
    }
    AccumulateLimits(sim.signals().controls, model.limits, dt, r.limits);
    if (sim.signals().loads.lookup.outside) r.outside_table_s += dt;
    if (!sim.Step()) {
      r.status = RunStatus::kNonFinite;
      r.reason = sim.failure();
      break;
    }
    ++r.steps;
    r.log.push_back(MakeRow(sim.state(), sim.signals()));
    if (sim.signals().kin.x_m >= stop_x) {
      const LogRow& before = r.log[r.log.size() - 2];
      r.terminal = Interpolate(before, r.log.back(), stop_x, model.schedule.At(stop_x));
      break;
    }
  }
  r.fuel_burned_kg = sim.state().fuel_burned_kg;
  return r;
}

}  // namespace vtol::sim
