#include "sim/envelope.h"

#include <fmt/format.h>

#include <cmath>

#include "base/log_schema.h"
#include "base/units.h"

namespace vtol::sim {
namespace {

// The breakpoint v is clamped to, if it lies beyond the grid.
std::optional<double> EdgeBeyond(const std::vector<double>& breakpoints, double v) {
  if (v < breakpoints.front()) return breakpoints.front();
  if (v > breakpoints.back()) return breakpoints.back();
  return std::nullopt;
}

double Beyond(const std::vector<double>& breakpoints, double v) {
  const std::optional<double> edge = EdgeBeyond(breakpoints, v);
  return edge ? v - *edge : 0;
}

void Widen(std::optional<Excursion>& worst, const char* quantity,
           const std::vector<double>& breakpoints, double value, const EnvelopeSample& s) {
  const std::optional<double> edge = EdgeBeyond(breakpoints, value);
  if (!edge || (worst && std::abs(value - *edge) <= worst->By())) return;
  worst = Excursion{quantity, value, *edge, s.t_s, s.x_m, s.phase};
}

std::string Describe(const Excursion& e, const char* name, double unit_mps, const char* unit,
                     const char* quantity) {
  const bool below = e.value_mps < e.limit_mps;
  return fmt::format(
      "{} {:.2f} m/s ({:.0f} {}), {:.2f} m/s {} the tables' {} {} ({:.0f} {}), at t = {:.2f} s, "
      "x = {:.1f} m ({})",
      name, e.value_mps, e.value_mps / unit_mps, unit, e.By(), below ? "below" : "above",
      below ? "lowest" : "highest", quantity, e.limit_mps / unit_mps, unit, e.t_s, e.x_m, e.phase);
}

}  // namespace

TableExcess ExcessBeyond(const tables::TrimTable& table, const aero::EarthVector& v_air_mps) {
  return {Beyond(table.speeds_mps(), v_air_mps.x), Beyond(table.descent_rates_mps(), v_air_mps.z)};
}

double Excursion::By() const {
  return std::abs(value_mps - limit_mps);
}

void AccumulateEnvelope(EnvelopeReport& report, const tables::TrimTable& table,
                        const EnvelopeSample& s) {
  const TableExcess excess = ExcessBeyond(table, s.v_air_mps);
  if (excess.vx_mps == 0 && excess.vz_mps == 0) return;
  report.seconds_outside += s.dt_s;
  const double tolerance = base::kTableExcessTolerance_mps;
  if (std::abs(excess.vx_mps) > tolerance || std::abs(excess.vz_mps) > tolerance) {
    report.seconds_beyond_tolerance += s.dt_s;
  }
  Widen(report.speed, "vx_air_mps", table.speeds_mps(), s.v_air_mps.x, s);
  Widen(report.descent_rate, "vz_air_mps", table.descent_rates_mps(), s.v_air_mps.z, s);
}

std::string EnvelopeWarning(const EnvelopeReport& r) {
  if (r.seconds_beyond_tolerance == 0) return "";
  std::string text = fmt::format(
      "the air-relative velocity left Tables B-II..B-IV for {:.2f} s ({:.2f} s by more than "
      "{} m/s), where the near-trim aerodynamics are held at the tables' edge",
      r.seconds_outside, r.seconds_beyond_tolerance, base::kTableExcessTolerance_mps);
  if (r.speed) {
    text += "; furthest: " + Describe(*r.speed, "V_x", units::kMpsPerKnot, "kt", "speed");
  }
  if (r.descent_rate) {
    text += std::string(r.speed ? "; and " : "; furthest: ") +
            Describe(*r.descent_rate, "V_z", units::kMpsPerFpm, "ft/min", "rate of descent");
  }
  return text;
}

}  // namespace vtol::sim
