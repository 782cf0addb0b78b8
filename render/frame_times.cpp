#include "render/frame_times.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.h"

namespace vtol::render {

double TimeAtX(const FlightLog& log, double x_m) {
  if (log.x_m.front() >= x_m) return log.t_s.front();
  for (size_t i = 1; i < log.size(); ++i) {
    if (log.x_m[i] >= x_m) {
      const double w = (x_m - log.x_m[i - 1]) / (log.x_m[i] - log.x_m[i - 1]);
      return log.t_s[i - 1] + w * (log.t_s[i] - log.t_s[i - 1]);
    }
  }
  throw Error(fmt::format("{}: the flight never reaches x = {} m (it ends at x = {:.1f} m)",
                          log.source.empty() ? "flight log" : log.source, x_m, log.x_m.back()));
}

FrameSchedule ScheduleFrames(const FlightLog& log, double fps, std::optional<double> start_x_m,
                             std::optional<double> end_x_m) {
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw Error(fmt::format("fps must be positive, got {}", fps));
  const double start_s = start_x_m ? TimeAtX(log, *start_x_m) : log.t_s.front();
  const double end_s = end_x_m ? TimeAtX(log, *end_x_m) : log.t_s.back();
  if (end_s < start_s) {
    throw Error(fmt::format("the end (t = {:.2f} s) comes before the start (t = {:.2f} s)", end_s,
                            start_s));
  }
  FrameSchedule schedule;
  schedule.start_s = start_s;
  schedule.fps = fps;
  schedule.frame_count = std::max<int64_t>(1, std::llround((end_s - start_s) * fps));
  return schedule;
}

}  // namespace vtol::render
