// The stored nominal (a guidance schedule) as plot series.
#pragma once

#include <vector>

#include "guidance/schedule.h"
#include "plot/figure.h"

namespace vtol::plot {

// The schedule's breakpoints inside [from_m, to_m] with both ends interpolated: exact for a
// schedule that is linear between its points.
std::vector<guidance::GuidancePoint> ScheduleOver(const guidance::GuidanceSchedule& schedule,
                                                  double from_m, double to_m);

// Which stored quantity a nominal series shows.
enum class Nominal { kAltitude, kVx, kVz };

// The nominal of `q` against range over [from_m, to_m]: altitude h_n = -z_n [m], V_xcn or
// V_zcn [m/s].
Series NominalSeries(const guidance::GuidanceSchedule& schedule, Nominal q, double from_m,
                     double to_m, const std::string& title);

}  // namespace vtol::plot
