// Physics fidelity: the same scene flown by several plant models, and their trajectories
// compared state to state. The approach is compared along range, the independent variable
// of its guidance (eqs. 16-17); the terminal phases, where the nominal holds its range
// (hover, descent), against time from the start of the nominal's hover, which the
// time-indexed terminal law flies alike in every run (docs/MODEL.md, "The plant models").
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "guidance/nominal_trajectory.h"
#include "sim/run.h"

namespace vtol::sim {

// One model's state at a point of a comparison's grid.
struct ComparedState {
  double x_m = 0, h_m = 0, vx_mps = 0, vz_mps = 0;
};

// How a log is cut for comparing. The range part is its leading rows over which x increases
// strictly and the nominal still advances: it ends at the first row where x does not
// increase, or that flies the nominal's hover or a later phase, or is on the runway. The
// time part is the rest, timed from the first row that flies the hover or a later phase.
struct LogSplit {
  std::size_t range_rows = 0;        // log[0, range_rows) is compared along range
  std::optional<double> origin_t_s;  // time zero of the time part; none: never hovered
};
LogSplit SplitLog(const std::vector<LogRow>& log, const guidance::NominalTrajectory& nominal);

// The state where the column `axis` of `rows` (increasing strictly along them) equals
// origin + at, linear between the two rows that straddle it; false outside the rows.
bool InterpolateAt(std::span<const LogRow> rows, double LogRow::*axis, double origin, double at,
                   ComparedState* out);

struct Comparison {
  std::vector<double> grid;                       // range x [m], or time from the origin [s]
  std::vector<std::vector<ComparedState>> state;  // [model][grid point]
};

struct PlantComparison {
  std::vector<LogSplit> splits;  // [model]
  // The range parts every step_m, from the latest start to the earliest end.
  Comparison along_range;
  // The time parts every step_s, over the span all of them cover; no grid point unless
  // every log has a time part with an origin.
  Comparison against_time;
};
PlantComparison CompareLogs(const std::vector<const std::vector<LogRow>*>& logs,
                            const guidance::NominalTrajectory& nominal, double step_m,
                            double step_s);

// Largest |model - model 0| over the grid, for each model (x is 0 along range, its grid).
std::vector<ComparedState> MaxDifferences(const Comparison& c);

}  // namespace vtol::sim
