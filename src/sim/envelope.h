// Where a run left the grid of Tables B-II..B-IV. The near-trim look-up clamps at the
// grid's edges (tables/breakpoints.h), so beyond them the aerodynamics are the edge's, not
// an extrapolation; a run says how far and how long, instead of doing so silently.
#pragma once

#include <optional>
#include <string>

#include "aero/body_axes.h"
#include "tables/trim_table.h"

namespace vtol::sim {

// How far the look-up velocity (the air-relative one) lies beyond the grid on each axis:
// negative below the first breakpoint, positive above the last, 0 within it. Logged as
// vx_beyond_table_mps, vz_beyond_table_mps.
struct TableExcess {
  double vx_mps = 0, vz_mps = 0;
};
TableExcess ExcessBeyond(const tables::TrimTable& table, const aero::EarthVector& v_air_mps);

// One quantity's worst excursion: the state where it lay furthest beyond the grid.
struct Excursion {
  const char* quantity = "";  // its log column: vx_air_mps or vz_air_mps
  double value_mps = 0;       // the look-up value
  double limit_mps = 0;       // the breakpoint it was clamped to
  double t_s = 0, x_m = 0;
  const char* phase = "";  // a string literal, as the log's
  double By() const;       // |value - limit|
};

struct EnvelopeReport {
  double seconds_outside = 0;  // the look-up clamped, by however little
  // Beyond the grid by more than base::kTableExcessTolerance_mps: what is called leaving it.
  double seconds_beyond_tolerance = 0;
  std::optional<Excursion> speed, descent_rate;  // the worst of each, if it ever left
};

// One state, flown for dt_s.
struct EnvelopeSample {
  const char* phase = "";
  double t_s = 0, x_m = 0, dt_s = 0;
  aero::EarthVector v_air_mps;
};
void AccumulateEnvelope(EnvelopeReport& report, const tables::TrimTable& table,
                        const EnvelopeSample& s);

// The warning for a run that went beyond the tolerance (empty for one that did not): how
// long, and each quantity's worst excursion in the tables' own units.
std::string EnvelopeWarning(const EnvelopeReport& report);

}  // namespace vtol::sim
