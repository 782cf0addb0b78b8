#include "plot/schedule_series.h"

#include <algorithm>

namespace vtol::plot {

std::vector<guidance::GuidancePoint> ScheduleOver(const guidance::GuidanceSchedule& schedule,
                                                  double from_m, double to_m) {
  if (from_m > to_m) std::swap(from_m, to_m);
  std::vector<guidance::GuidancePoint> out = {schedule.At(from_m)};
  out.front().x_m = from_m;
  for (const guidance::GuidancePoint& p : schedule.points()) {
    if (p.x_m > from_m && p.x_m < to_m) out.push_back(p);
  }
  guidance::GuidancePoint last = schedule.At(to_m);
  last.x_m = to_m;
  if (to_m > from_m) out.push_back(last);
  return out;
}

Series NominalSeries(const guidance::GuidanceSchedule& schedule, Nominal q, double from_m,
                     double to_m, const std::string& title) {
  Series s{title, {}, {}, NominalStyle()};
  for (const guidance::GuidancePoint& p : ScheduleOver(schedule, from_m, to_m)) {
    s.x.push_back(p.x_m);
    s.y.push_back(q == Nominal::kAltitude ? -p.zn_m : q == Nominal::kVx ? p.vxcn_mps : p.vzcn_mps);
  }
  return s;
}

}  // namespace vtol::plot
