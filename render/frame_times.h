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

// Frames covering the log from start_x_m (default: its first row) to end_x_m (default:
// its last row): round(duration * fps) frames, at least one. Throws Error for fps <= 0, an
// end before the start, or more than kMaxFrames frames (render/work_limits.h).
FrameSchedule ScheduleFrames(const FlightLog& log, double fps, std::optional<double> start_x_m,
                             std::optional<double> end_x_m);

}  // namespace vtol::render
