// The frame's overlay: a panel of the flight state (time, range, altitude, velocities,
// the wind and its gusts when the log has them, pitch, stick positions, phase, camera) at
// the top left, under it a warning while the flight is outside the aerodynamic tables, and
// the strip chart at the bottom right.
#pragma once

#include <string>
#include <vector>

#include "render/edge_smoothing.h"
#include "render/flight_log.h"
#include "render/overlay_painter.h"
#include "render/strip_chart.h"

namespace vtol::render {

// One line of the panel: a label, and a reading right-aligned at the panel's edge. A wind
// line has two readings, x and z: the first stands right-aligned in a column of its own,
// so that neither moves when the other changes sign or width.
struct OverlayRow {
  std::string label;
  std::string value;
  std::string first_value = "";  // none on one-reading lines
};

// The panel's lines below its header (the phase). The wind at the aircraft and the part of
// it that is gusts and turbulence get a line each, x then z, when the sample has them (a
// log from before vtolsim logged the wind has none): x positive downrange (a tailwind), z
// positive down, as the log and as "Vz (descent +)" above them.
std::vector<OverlayRow> OverlayRows(const FlightSample& sample, const std::string& camera_name);

// Batches the overlay into painter (the caller flushes). chart may be null.
// covered, if given, receives the panels' rectangles (left alone by edge smoothing).
void DrawOverlay(OverlayPainter* painter, const FlightSample& sample, const StripChart* chart,
                 const std::string& camera_name, int width_px, int height_px,
                 std::vector<SkipRect>* covered = nullptr);

// A reading for the panel: `value` formatted by the fmt `format` (e.g. "{:+.2f} m/s"), or
// "--" when it is not finite (the log does not carry it). A value that rounds to zero
// shows no minus sign: "-0.00" of a helicopter at rest reads as motion.
std::string FormatReading(double value, const char* format);

// The mark of a sample beyond the grid of Tables B-II..B-IV by more than
// base::kTableExcessTolerance_mps, in the tables' units: "outside tables: Vx -4.1 kt < 0 kt"
// (and the rate of descent in ft/min); "" within it, or for a log without the columns.
std::string OutsideTablesText(const FlightSample& sample);

// The phase as the panel's header shows it: "final-deceleration" -> "FINAL DECELERATION";
// "--" for a log without phases, as for the other channels a log may lack.
std::string PhaseLabel(std::string phase);

// The overlay's text size for a frame height: 20 px at 720 p, scaled, at least 10 px.
float OverlayTextPx(int height_px);

}  // namespace vtol::render
