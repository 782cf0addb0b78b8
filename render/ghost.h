// The ghost of a compare video (issue 18): a second run's aircraft drawn translucent in the
// frame of the first, at its own pose at the same time t (a shared clock: frame i shows
// both runs at t_i), so that a point-mass model's error against the rigid body is seen.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/flight_log.h"

namespace vtol::render {

// How opaque the ghost is: the scene behind it shows through at 60 %.
constexpr float kGhostAlpha = 0.4f;

// The second run in a frame: its state at the frame's time, and the two runs' names.
struct Ghost {
  FlightSample sample;
  std::string solid_label;  // the first run (drawn solid, followed by the camera)
  std::string ghost_label;  // the second run (drawn translucent)
};

// A run's name for the legend: the run directory's name ("rigid", "point-mass" in the output
// of `vtolsim compare`), or for a log file the directory it lies in.
std::string RunLabel(const std::filesystem::path& log_csv_or_run_dir);

// Throws Error unless the two logs share a clock: their first times the same (to 1 ms, a
// tenth of the smallest step vtolsim logs), so that one t means one instant of both
// flights. The message names both logs and their start times.
void CheckSharedClock(const FlightLog& solid, const FlightLog& ghost);

// The legend's lines: which aircraft is which, and the ghost's offset from the solid one
// (x and altitude, m) at this instant: the model error the picture shows.
std::vector<std::string> GhostLegendLines(const FlightSample& solid, const Ghost& ghost);

}  // namespace vtol::render
