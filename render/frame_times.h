// The video's clock: frame i shows the flight at t = start_s + i / fps exactly, the log
// being interpolated between its steps, whatever the simulation's step was.
#pragma once

#include <cstdint>
#include <optional>

#include "render/flight_log.h"

namespace vtol::render {

struct FrameSchedule {
  double start_s = 0.0;
  double fps = 30.0;
  int64_t frame_count = 0;

  double TimeOf(int64_t frame) const { return start_s + static_cast<double>(frame) / fps; }
};

// The first time the flight reaches x_m (interpolated between rows). Throws Error when
// the log never gets there.
double TimeAtX(const FlightLog& log, double x_m);

// The part of a flight a video films: by range (where the flight first reaches an x) or by
// time (the log's t_s, seconds of flight), not both; an end left out is the log's last row,
// a start its first.
struct FrameSegment {
  std::optional<double> start_x_m;
  std::optional<double> end_x_m;
  std::optional<double> start_t_s;
  std::optional<double> end_t_s;

  bool ByRange() const { return start_x_m || end_x_m; }
  bool ByTime() const { return start_t_s || end_t_s; }
};

// Throws Error for a segment by range and by time at once (which would the end be?).
void CheckSegment(const FrameSegment& segment);

// Frames covering the segment of the log: round(duration * fps) frames, at least one. Throws
// Error for fps <= 0, a segment of both kinds, a range the flight never reaches or a time
// outside the log, an end before the start, or more than kMaxFrames frames
// (render/work_limits.h).
FrameSchedule ScheduleFrames(const FlightLog& log, double fps, const FrameSegment& segment);
// The same by range: from start_x_m (default: the log's first row) to end_x_m (its last).
FrameSchedule ScheduleFrames(const FlightLog& log, double fps, std::optional<double> start_x_m,
                             std::optional<double> end_x_m);

}  // namespace vtol::render
