// What every figure of a study shares: the outputs of cases.csv the figures show (column,
// name, symbol, unit), the title naming the study, and labels for its keys and values.
#pragma once

#include <string>
#include <vector>

#include "plot/study_files.h"

namespace vtol::plot {

struct StudyOutput {
  const char* column;  // of cases.csv
  const char* stem;    // the histogram's file name, hist_<stem>
  const char* name;    // in panel titles
  const char* symbol;  // gnuplot enhanced text
  const char* unit;
};

// The terminal errors (at the stop range, start-flare by default): δh_f, δV_xf, δV_zf.
const std::vector<StudyOutput>& TerminalOutputs();
// The touchdown's sink rate, downrange speed and point on the runway.
const std::vector<StudyOutput>& TouchdownOutputs();

// "mc1000.toml — 1000 cases": the title of every figure of the study.
std::string StudyTitle(const StudyFiles& study);

// Whether the cases were flown to touchdown (some case has a touchdown point).
bool HasTouchdowns(const StudyFiles& study);

// "δh_f [m]".
std::string AxisLabel(const StudyOutput& output);

// The unit a scene key's name ends in ("_mps": "m/s"); empty for none ("mass_factor").
std::string KeyUnit(const std::string& key);

// A scene key as an axis label, with its unit:
// "initial.altitude_offset_m" -> "initial.altitude\_offset\_m [m]".
std::string KeyAxisLabel(const std::string& key);

// A key and its value, "wind.wx\_mps = -10 m/s".
std::string KeyValueLabel(const std::string& key, double value);

// "+0.012": a signed number to the decimals of three significant digits of `scale` (e.g. a
// standard deviation), so the values of one figure are written alike.
std::string SignedAtScale(double value, double scale);
// The same without the sign, of |value|: a width, a radius, a standard deviation.
std::string MagnitudeAtScale(double value, double scale);

}  // namespace vtol::plot
