// Physics fidelity: the same scene flown by several plant models, and their trajectories
// compared along range (the independent variable of the guidance).
#pragma once

#include <string>
#include <vector>

#include "sim/run.h"

namespace vtol::sim {

// One model's state at a range, interpolated in x from its log.
struct StateAtRange {
  double h_m = 0, vx_mps = 0, vz_mps = 0;
};

// The log's altitude and velocities at x_m, linear between the two rows that straddle it;
// requires x to increase along the log (the approach never flies backwards); returns
// false outside the log's range.
bool InterpolateAtRange(const std::vector<LogRow>& log, double x_m, StateAtRange* out);

struct RangeComparison {
  std::vector<double> x_m;                       // the common range grid
  std::vector<std::vector<StateAtRange>> state;  // [model][grid point]
};

// Samples every log on a grid of `step_m` from the latest start to the earliest end.
RangeComparison CompareAlongRange(const std::vector<const std::vector<LogRow>*>& logs,
                                  double step_m);

// Largest |model - reference| over the grid, for each model against model 0.
struct MaxDifference {
  double h_m = 0, vx_mps = 0, vz_mps = 0;
};
std::vector<MaxDifference> MaxDifferences(const RangeComparison& c);

}  // namespace vtol::sim
