#include "sim/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "base/units.h"
#include "sim/simulation.h"

namespace vtol::sim {
namespace {

constexpr double kRepresentableMassFraction = 0.2;

LogRow MakeRow(const Simulation& sim, double windsock_wx_mps) {
  using units::kDegPerRad;
  const SimState& state = sim.state();
  const StepSignals& s = sim.signals();
  const auto phase = static_cast<std::size_t>(s.guidance.phase);
  const TableExcess excess = ExcessBeyond(sim.model().trim, s.v_air_mps);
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
          s.guidance.zn_m,
          -s.guidance.zn_m,
          s.v_air_mps.x,
          s.v_air_mps.z,
          s.guidance.xn_m,
          state.plant.ground.load_N,
          s.wind.wx_mps,
          s.wind.wz_mps,
          s.gust.wx_mps,
          s.gust.wz_mps,
          windsock_wx_mps,
          s.sensed.x_m,
          -s.sensed.z_m,
          s.sensed.vx_mps,
          s.sensed.vz_mps,
          excess.vx_mps,
          excess.vz_mps,
          state.touchdown ? kOnGroundPhase : sim.guidance().nominal.phases().at(phase).name};
}

void AccumulateLimits(const StepSignals& s, const fcs::ControlLimits& lim,
                      const guidance::CommandLimits& cmd, double dt, LimitTimes& t) {
  const fcs::FcsOutput& c = s.controls;
  if (c.dc_unsaturated_cm <= lim.dc_min_cm) t.collective_min_s += dt;
  if (c.dc_unsaturated_cm >= lim.dc_max_cm) t.collective_max_s += dt;
  if (c.de_unsaturated_cm <= lim.de_min_cm) t.longitudinal_min_s += dt;
  if (c.de_unsaturated_cm >= lim.de_max_cm) t.longitudinal_max_s += dt;
  const guidance::VelocityCommand& v = s.guidance.command;  // before LimitCommand
  if (v.vxc_mps <= cmd.vxc_min_mps) t.vxc_min_s += dt;
  if (v.vxc_mps >= cmd.vxc_max_mps) t.vxc_max_s += dt;
  if (v.vzc_mps <= cmd.vzc_min_mps) t.vzc_min_s += dt;
  if (v.vzc_mps >= cmd.vzc_max_mps) t.vzc_max_s += dt;
}

// The flying-quality sample of a row, and of the step from `before` to it (none if dt_s = 0).
QualitySample QualitiesOf(const Simulation& sim, const LogRow& row, const LogRow& before,
                          double dt_s) {
  return {row.phase,
          row.t_s,
          row.theta_deg,
          row.q_dps,
          !sim.state().touchdown,
          sim.signals().loads.lookup.trim.theta_o_rad * units::kDegPerRad,
          dt_s,
          before.vx_mps,
          before.vz_mps,
          row.vx_mps,
          row.vz_mps};
}

// Every column of the row a fraction f of the way from a to b (the phase is a's).
LogRow Between(const LogRow& a, const LogRow& b, double f) {
  LogRow row = a;
#define VTOL_LOG_ROW_BETWEEN(name) row.name = a.name + (b.name - a.name) * f;
  VTOL_LOG_NUMBER_COLUMNS(VTOL_LOG_ROW_BETWEEN)
#undef VTOL_LOG_ROW_BETWEEN
  return row;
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

RunStatus FaultStatus(Fault f) {
  switch (f) {
    case Fault::kDiverged:
      return RunStatus::kDiverged;
    case Fault::kGroundImpact:
      return RunStatus::kGroundImpact;
    case Fault::kLeftEnvelope:
      return RunStatus::kLeftEnvelope;
  }
  return RunStatus::kDiverged;
}

}  // namespace

LogRow LogRowOf(const Simulation& sim) {
  return MakeRow(sim, WindAt(sim.scene().wind, 0, kWindsockHeight_m).wx_mps);
}

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kReachedStop:
      return "reached-stop";
    case RunStatus::kLanded:
      return "landed";
    case RunStatus::kHardLanding:
      return "hard-landing";
    case RunStatus::kCrashed:
      return "crashed";
    case RunStatus::kDiverged:
      return ToString(Fault::kDiverged);
    case RunStatus::kGroundImpact:
      return ToString(Fault::kGroundImpact);
    case RunStatus::kLeftEnvelope:
      return ToString(Fault::kLeftEnvelope);
    case RunStatus::kTimeout:
      return "timeout";
  }
  return "?";
}

std::optional<RunStatus> RunStatusNamed(std::string_view name) {
  for (const RunStatus s : {RunStatus::kReachedStop, RunStatus::kLanded, RunStatus::kHardLanding,
                            RunStatus::kCrashed, RunStatus::kDiverged, RunStatus::kGroundImpact,
                            RunStatus::kLeftEnvelope, RunStatus::kTimeout}) {
    if (name == ToString(s)) return s;
  }
  return std::nullopt;
}

bool Succeeded(RunStatus status) {
  return status == RunStatus::kReachedStop || status == RunStatus::kLanded;
}

bool IsLandingOutcome(RunStatus status) {
  return status == RunStatus::kLanded || status == RunStatus::kHardLanding ||
         status == RunStatus::kCrashed;
}

namespace {

// Watches the landing: the first contact, then the gear's worst, then rest.
class TouchdownWatch {
 public:
  // Returns true once the helicopter is at rest on the runway. `before` is the log row of
  // the state the last step started from: the runway's force already acts during the step
  // that first touches, so the impact (the sink rate the drop tests mean) is that state's.
  bool Observe(const Simulation& sim, const LogRow& before, bool point_mass, double dc_min_cm) {
    const plant::GroundContact& g = sim.state().plant.ground;
    const plant::Kinematics& k = sim.signals().kin;
    const double t = sim.state().t_s;
    if (!report_ && g.touching) {
      report_.emplace();
      report_->t_s = before.t_s;
      report_->x_m = before.x_m;
      report_->vz_mps = before.vz_mps;
      report_->vx_mps = before.vx_mps;
      report_->theta_deg = before.theta_deg;
    }
    if (!report_) return false;
    report_->peak_gear_load_N = std::max(report_->peak_gear_load_N, g.load_N);
    report_->max_penetration_m = std::max(report_->max_penetration_m, g.penetration_m);
    report_->max_bounce_m = std::max(report_->max_bounce_m, g.clearance_m);
    // A point mass stops where it meets the ground; the rigid body must settle, with the
    // collective fully down.
    const bool still = std::abs(k.vx_mps) < 0.01 && std::abs(k.vz_mps) < 0.01 &&
                       std::abs(k.q_radps) < 1e-3 && sim.signals().controls.dc_cm <= dc_min_cm &&
                       g.touching;
    still_since_s_ = still ? std::min(still_since_s_, t) : INFINITY;
    if (point_mass || t - still_since_s_ >= kRestHold_s) {
      report_->rest_t_s = t;
      return true;
    }
    return false;
  }
  const std::optional<TouchdownReport>& report() const { return report_; }

 private:
  static constexpr double kRestHold_s = 2.0;  // still for this long counts as at rest
  std::optional<TouchdownReport> report_;
  double still_since_s_ = INFINITY;
};

RunStatus StatusOf(LandingOutcome o) {
  switch (o) {
    case LandingOutcome::kLanded:
      return RunStatus::kLanded;
    case LandingOutcome::kHardLanding:
      return RunStatus::kHardLanding;
    case LandingOutcome::kCrashed:
      return RunStatus::kCrashed;
  }
  return RunStatus::kCrashed;
}

// The landing's outcome, from everything seen since the first contact. It becomes the
// run's status unless the run timed out (exit 1 then; the outcome is still recorded). A run
// that faults after the first contact has crashed.
void Judge(const LandingCriteria& criteria, RunResult& r) {
  TouchdownReport& td = *r.touchdown;
  const bool faulted = r.status != RunStatus::kLanded && r.status != RunStatus::kTimeout;
  const LandingJudgement j =
      JudgeLanding({td.vz_mps, std::abs(td.vx_mps), td.theta_deg * units::kRadPerDeg,
                    td.peak_gear_load_N, faulted ? r.reason : "", td.max_penetration_m},
                   criteria);
  td.outcome = j.outcome;
  td.outcome_reason = j.reason;
  if (r.status == RunStatus::kTimeout) return;
  r.status = StatusOf(j.outcome);
  r.reason = j.reason;
}

}  // namespace

RunResult RunScene(const SimModel& model, const SceneDef& scene, const RunOptions& options) {
  const double dt = scene.sim.dt_s;
  const double stop_x = scene.sim.stop_x_m;
  const bool to_touchdown = scene.sim.stop == SceneDef::Sim::Stop::kTouchdown;
  const bool point_mass = scene.sim.model != plant::PlantModel::kRigid;
  Simulation sim(model, scene);
  RunResult r;
  // Tables B-II..B-IV were computed at 13,400 lb (the vehicle's reference mass); the near-trim
  // model of eqs. (20)-(22) linearises about them, and far from that weight the trim itself would
  // differ.
  const double mass_ratio = sim.model().vehicle.mass_kg * scene.initial.mass_factor /
                            sim.model().vehicle.reference_mass_kg;
  if (std::abs(mass_ratio - 1) > kRepresentableMassFraction) {
    r.warnings.push_back(fmt::format(
        "the initial mass is {:.2f} times the mass the trim tables were computed at; they "
        "represent masses within {:.0f} % of it only",
        mass_ratio, kRepresentableMassFraction * 100));
  }
  if (options.keep_log) r.log.reserve(static_cast<std::size_t>(scene.sim.max_time_s / dt * 0.25));
  // The windsock by the runway (its wind taken at x = 0) shows the steady wind at its height.
  const double windsock_wx_mps = WindAt(scene.wind, 0, kWindsockHeight_m).wx_mps;
  // The caller's guidance law, asked at every state before its row is made.
  const auto command = [&] {
    if (options.command_law) sim.SetCommand(options.command_law(sim));
  };
  command();
  LogRow now = MakeRow(sim, windsock_wx_mps),
         before = now;  // the rows of the last step's end and start
  const auto keep = [&] {
    if (options.keep_log) r.log.push_back(now);
    // A station passed: the row there, between the step's ends (the start's own row for a
    // station at or behind it).
    const auto& stations = options.stations_x_m;
    while (r.at_stations.size() < stations.size() && now.x_m >= stations[r.at_stations.size()]) {
      const double xs = stations[r.at_stations.size()];
      r.at_stations.push_back(now.x_m > before.x_m
                                  ? Between(before, now, (xs - before.x_m) / (now.x_m - before.x_m))
                                  : now);
    }
  };
  keep();
  AccumulateQualities(r.flying_qualities, QualitiesOf(sim, now, before, 0));
  TouchdownWatch watch;
  while (true) {
    if (sim.state().t_s >= scene.sim.max_time_s) {
      r.status = RunStatus::kTimeout;
      r.reason = fmt::format(
          "did not {} within {} s",
          to_touchdown ? "land and come to rest" : fmt::format("reach x = {} m", stop_x),
          scene.sim.max_time_s);
      break;
    }
    AccumulateLimits(sim.signals(), sim.model().limits, sim.model().command_limits, dt, r.limits);
    AccumulateEnvelope(r.envelope, sim.model().trim,
                       {now.phase, now.t_s, now.x_m, dt, sim.signals().v_air_mps});
    if (!sim.Step()) {
      r.status = FaultStatus(sim.fault()->kind);
      r.reason = sim.fault()->reason;
      break;
    }
    ++r.steps;
    command();
    before = now;
    now = MakeRow(sim, windsock_wx_mps);
    keep();
    AccumulateQualities(r.flying_qualities, QualitiesOf(sim, now, before, dt));
    if (!r.passed_stop_x && sim.signals().kin.x_m >= stop_x) {
      r.passed_stop_x = true;
      r.terminal = Interpolate(before, now, stop_x, sim.guidance().approach.At(stop_x));
      if (!to_touchdown) break;
    }
    if (to_touchdown && watch.Observe(sim, before, point_mass, sim.model().limits.dc_min_cm)) {
      r.status = RunStatus::kLanded;  // judged below
      break;
    }
  }
  r.touchdown = watch.report();
  r.schedule = sim.guidance().approach;
  if (r.touchdown) Judge(sim.model().landing, r);
  r.fuel_burned_kg = sim.state().fuel_burned_kg;
  if (std::string w = EnvelopeWarning(r.envelope); !w.empty()) r.warnings.push_back(std::move(w));
  return r;
}

}  // namespace vtol::sim
