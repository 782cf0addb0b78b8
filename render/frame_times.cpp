#include "render/frame_times.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/error.h"
#include "render/work_limits.h"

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
  // Counted in double first: past 9.2e18 frames llround's int64_t overflows (a log ending at
  // t = 1e18 s once came out as one frame), and long before that the render would not end.
  const double frames = std::round((end_s - start_s) * fps);
  if (!(frames <= static_cast<double>(kMaxFrames))) {
    throw Error(fmt::format(
        "{}: {:.3g} frames ({:.3g} s of flight at {} frames/s), and a video has at most {} "
        "(an hour at 240 frames/s, render/work_limits.h): lower --fps, or render a part of the "
        "flight with --start-x/--end-x",
        log.source.empty() ? "flight log" : log.source, frames, end_s - start_s, fps, kMaxFrames));
  }
  FrameSchedule schedule;
  schedule.start_s = start_s;
  schedule.fps = fps;
  schedule.frame_count = std::max<int64_t>(1, static_cast<int64_t>(frames));
  return schedule;
}

}  // namespace vtol::render
