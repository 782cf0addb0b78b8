#include "guidance/guidance_law.h"

#include <algorithm>
#include <cmath>

#include "tables/breakpoints.h"

namespace vtol::guidance {

namespace {

// The lead of TerminalGuidance::vx_lead_mps at each of `times_s` (from t0_s along the
// nominal): de/dt = lag da_xn/dt - K_IVx e from e = 0 at the switch (where the approach
// flew level at constant speed), integrated implicitly in steps of at most 10 ms.
std::vector<double> VelocityLead(const NominalTrajectory& nominal, double t0_s,
                                 const std::vector<double>& times_s, const VelocityLoop& loop) {
  constexpr double kMaxStep_s = 0.01;
  std::vector<double> lead(times_s.size(), 0.0);
  if (loop.lag_s == 0) return lead;
  double e = 0, a = nominal.AtTime(t0_s).ax_mps2, t = 0;
  for (std::size_t i = 1; i < times_s.size(); ++i) {
    const int n = static_cast<int>(std::ceil((times_s[i] - t) / kMaxStep_s));
    const double h = (times_s[i] - t) / n;
    for (int k = 1; k <= n; ++k) {
      const double a_next = nominal.AtTime(t0_s + t + h * k).ax_mps2;
      e = (e + loop.lag_s * (a_next - a)) / (1 + loop.integral_per_s * h);
      a = a_next;
    }
    t = times_s[i];
    lead[i] = e;
  }
  return lead;
}

}  // namespace

TerminalGuidance MakeTerminalGuidance(const NominalTrajectory& nominal, double x_switch_m,
                                      const AxisWeights& x, const AxisWeights& z,
                                      const VelocityLoop& loop_x) {
  TerminalGuidance t;
  t.t_nominal_at_switch_s = nominal.TimeAtRange(x_switch_m);
  const double duration_s = nominal.duration_s() - t.t_nominal_at_switch_s;
  t.gains = SynthesizeTimeGains(x, z, duration_s, 0.1);
  for (const auto& g : t.gains) t.gain_times_s.push_back(g.t_s);
  t.vx_lead_mps = VelocityLead(nominal, t.t_nominal_at_switch_s, t.gain_times_s, loop_x);
  return t;
}

GuidanceOutput EvaluateGuidance(const GuidanceModel& g, const GuidanceState& s, double t_s,
                                double x_m, double z_m) {
  GuidanceOutput out;
  if (!s.terminal || !g.terminal) {
    const GuidancePoint p = g.approach.At(x_m);
    out.command = ComputeVelocityCommand(p, z_m);  // eqs. (16)-(17)
    out.xn_m = x_m;
    out.zn_m = p.zn_m;
    out.vxn_mps = p.vxcn_mps;
    out.vzn_mps = p.vzcn_mps;
    out.cx_per_s = p.cvx_per_s;
    out.cz_per_s = p.cvz_per_s;
    out.phase = g.nominal.PhaseAtRange(x_m);
    return out;
  }
  const TerminalGuidance& term = *g.terminal;
  const double since_switch_s = t_s - s.t_switch_s;
  const NominalState n = g.nominal.AtTime(term.t_nominal_at_switch_s + since_switch_s);
  const tables::Bracket b = tables::FindBracket(term.gain_times_s, since_switch_s);
  const TimeGainSample& lo = term.gains[b.lower];
  const std::size_t upper = std::min(b.lower + 1, term.gains.size() - 1);
  const TimeGainSample& hi = term.gains[upper];
  out.cx_per_s = tables::Lerp(lo.cx_per_s, hi.cx_per_s, b.fraction);
  out.cz_per_s = tables::Lerp(lo.cz_per_s, hi.cz_per_s, b.fraction);
  const double lead_mps =
      tables::Lerp(term.vx_lead_mps[b.lower], term.vx_lead_mps[upper], b.fraction);
  // The same law as eqs. (16)-(17), each axis fed back on its own position error, V_x led
  // by what its loop needs to follow the nominal.
  out.command = {n.vx_mps + lead_mps - out.cx_per_s * (x_m - n.x_m),
                 n.vz_mps - out.cz_per_s * (z_m - n.z_m)};
  out.xn_m = n.x_m;
  out.zn_m = n.z_m;
  out.vxn_mps = n.vx_mps;
  out.vzn_mps = n.vz_mps;
  out.phase = n.phase;
  return out;
}

GuidanceState AdvanceGuidance(const GuidanceModel& g, const GuidanceState& s, double t_s,
                              double x_m) {
  if (s.terminal || !g.terminal || x_m < g.approach.last_x_m()) return s;
  // The step that crossed the switch range went past it: the nominal's clock starts where
  // the aircraft is, so that the law takes over with no error in x (and no jump in V_xc).
  return {true, t_s - (g.nominal.TimeAtRange(x_m) - g.terminal->t_nominal_at_switch_s)};
}

}  // namespace vtol::guidance
