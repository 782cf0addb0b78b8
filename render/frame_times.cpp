#include "render/frame_times.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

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

namespace {

std::string SourceOf(const FlightLog& log) {
  return log.source.empty() ? "flight log" : log.source;
}

// A time of the segment, which must lie within the log (no pose to show outside it).
double TimeInLog(const FlightLog& log, double t_s) {
  if (!(t_s >= log.t_s.front() && t_s <= log.t_s.back())) {
    throw Error(
        fmt::format("{}: t = {} s lies outside the flight, which the log covers from t = "
                    "{:.2f} s to t = {:.2f} s",
                    SourceOf(log), t_s, log.t_s.front(), log.t_s.back()));
  }
  return t_s;
}

}  // namespace

void CheckSegment(const FrameSegment& segment) {
  if (segment.ByRange() && segment.ByTime()) {
    throw Error(
        "a segment of the flight is by range (start and end x) or by time (start and end t), "
        "not both");
  }
  const auto& [start, end] = segment.ByTime() ? std::pair(segment.start_t_s, segment.end_t_s)
                                              : std::pair(segment.start_x_m, segment.end_x_m);
  if (start && end && *end < *start) {
    throw Error(fmt::format("the segment ends ({} {}) before it starts ({} {})",
                            segment.ByTime() ? "t =" : "x =", *end,
                            segment.ByTime() ? "t =" : "x =", *start));
  }
}

FrameSchedule ScheduleFrames(const FlightLog& log, double fps, std::optional<double> start_x_m,
                             std::optional<double> end_x_m) {
  FrameSegment segment;
  segment.start_x_m = start_x_m;
  segment.end_x_m = end_x_m;
  return ScheduleFrames(log, fps, segment);
}

FrameSchedule ScheduleFrames(const FlightLog& log, double fps, const FrameSegment& segment) {
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw Error(fmt::format("fps must be positive, got {}", fps));
  CheckSegment(segment);
  double start_s = log.t_s.front();
  double end_s = log.t_s.back();
  if (segment.start_x_m) start_s = TimeAtX(log, *segment.start_x_m);
  if (segment.end_x_m) end_s = TimeAtX(log, *segment.end_x_m);
  if (segment.start_t_s) start_s = TimeInLog(log, *segment.start_t_s);
  if (segment.end_t_s) end_s = TimeInLog(log, *segment.end_t_s);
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
        "flight with --start-x/--end-x or --start-t/--end-t",
        SourceOf(log), frames, end_s - start_s, fps, kMaxFrames));
  }
  FrameSchedule schedule;
  schedule.start_s = start_s;
  schedule.fps = fps;
  schedule.frame_count = std::max<int64_t>(1, static_cast<int64_t>(frames));
  return schedule;
}

}  // namespace vtol::render
