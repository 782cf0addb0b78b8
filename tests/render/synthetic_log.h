// A test fixture of the renderer's tests and benchmark, not part of the renderer: a
// nominal-looking approach log made without the simulator. Level at 250 m to x = -3000 m,
// a transition onto a 0.1 glide slope (2.5 m/s at 25 m/s) to x = -2600 m, the glide slope
// to x = -600 m (h = 30 m), then, when asked for, a flare to touchdown at x = 0; each row
// labelled with its segment as vtolsim labels its phases. The flown path wanders a few
// metres about the nominal so that the strip chart shows an error, in a steady 4 m/s
// headwind (W_x = -4 m/s, what the windsock shows) with gusts of 1.5 m/s along x and 0.5 m/s
// vertically.
#pragma once

#include <filesystem>

#include "render/flight_log.h"

namespace vtol::render {

FlightLog MakeSyntheticApproach(double end_x_m = -600.0, double dt_s = 0.05);

// Writes it as vtolsim writes log.csv: every column of base/log_schema.h, in its order
// (those the log does not hold as plausible constants). Throws Error when the file cannot be
// written.
void WriteFlightLogCsv(const FlightLog& log, const std::filesystem::path& path);

}  // namespace vtol::render
