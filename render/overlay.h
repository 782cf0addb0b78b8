// The frame's overlay: a panel of the flight state (time, range, altitude, velocities,
// pitch, stick positions, phase, camera) at the top left and the strip chart at the bottom
// right.
#pragma once

#include <string>
#include <vector>

#include "render/edge_smoothing.h"
#include "render/flight_log.h"
#include "render/overlay_painter.h"
#include "render/strip_chart.h"

namespace vtol::render {

// Batches the overlay into painter (the caller flushes). chart may be null.
// covered, if given, receives the panels' rectangles (left alone by edge smoothing).
void DrawOverlay(OverlayPainter* painter, const FlightSample& sample, const StripChart* chart,
                 const std::string& camera_name, int width_px, int height_px,
                 std::vector<SkipRect>* covered = nullptr);

// A reading for the panel: `value` formatted by the fmt `format` (e.g. "{:+.2f} m/s"), or
// "--" when it is not finite (the log does not carry it). A value that rounds to zero
// shows no minus sign: "-0.00" of a helicopter at rest reads as motion.
std::string FormatReading(double value, const char* format);

// The phase as the panel's header shows it: "final-deceleration" -> "FINAL DECELERATION";
// "--" for a log without phases, as for the other channels a log may lack.
std::string PhaseLabel(std::string phase);

// The overlay's text size for a frame height: 20 px at 720 p, scaled, at least 10 px.
float OverlayTextPx(int height_px);

}  // namespace vtol::render
