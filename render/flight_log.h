// FlightLog: the time series the renderer draws, read from a run's log.csv (or filled in
// memory by a caller), and FlightSample, the state at one instant interpolated from it.
//
// Columns are taken by name (base/log_schema.h, the names vtolsim writes); the reader checks
// every column, the renderer takes the ones below. Required: t_s, x_m, theta_deg and h_m
// (or z_m, altitude = -z_m). Optional columns missing from the file are NaN, and a missing
// phase is "", all shown as "--" in the overlay. Frames (report frame): x downrange,
// negative before touchdown; altitude h up; V_z positive in descent; theta nose-up
// positive; the wind's W_x positive toward +x (a tailwind on the approach), W_z positive
// down.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace vtol::render {

struct FlightLog {
  std::string source;              // file name, for messages
  std::vector<double> t_s;         // time, strictly increasing
  std::vector<double> x_m;         // downrange position; touchdown point at 0
  std::vector<double> h_m;         // altitude above the runway
  std::vector<double> theta_deg;   // pitch attitude, nose-up positive
  std::vector<double> vx_mps;      // horizontal velocity (NaN if not logged)
  std::vector<double> vz_mps;      // vertical velocity, positive in descent (NaN if absent)
  std::vector<double> de_cm;       // longitudinal stick (NaN if absent)
  std::vector<double> dc_cm;       // collective stick (NaN if absent)
  std::vector<double> hn_m;        // nominal-path altitude at this x (NaN if absent)
  std::vector<std::string> phase;  // phase label per row; empty if the log has none
  // The wind, logged since vtolsim models disturbances; NaN in older logs, as the other
  // optional channels. A log filled in memory may leave these empty instead.
  std::vector<double> wx_mps;           // wind at the aircraft, gusts and turbulence included
  std::vector<double> wz_mps;           //   (its W_z, positive down)
  std::vector<double> gust_x_mps;       // the part of it that is gusts and turbulence
  std::vector<double> gust_z_mps;       //   (positive down)
  std::vector<double> windsock_wx_mps;  // steady W_x at 6.1 m by the runway: what the sock shows
  // The tables' look-up velocity (air-relative) and how far it lies beyond their grid
  // (< 0 below, > 0 above, 0 within): NaN in older logs, may be empty in memory.
  std::vector<double> vx_air_mps, vz_air_mps;
  std::vector<double> vx_beyond_table_mps, vz_beyond_table_mps;

  std::size_t size() const { return t_s.size(); }
};

struct FlightSample {
  static constexpr double kNoWind = std::numeric_limits<double>::quiet_NaN();

  double t_s = 0.0;
  double x_m = 0.0;
  double h_m = 0.0;
  double theta_deg = 0.0;
  double vx_mps = 0.0;
  double vz_mps = 0.0;
  double de_cm = 0.0;
  double dc_cm = 0.0;
  double hn_m = 0.0;
  // NaN when the log has no wind: the overlay leaves its wind lines out and the windsock
  // hangs limp.
  double wx_mps = kNoWind;
  double wz_mps = kNoWind;
  double gust_x_mps = kNoWind;
  double gust_z_mps = kNoWind;
  double windsock_wx_mps = kNoWind;
  double vx_air_mps = kNoWind, vz_air_mps = kNoWind;  // NaN when the log has no such columns
  double vx_beyond_table_mps = kNoWind, vz_beyond_table_mps = kNoWind;
  std::string phase;  // "" when the log has no phase column
};

// Reads `path` (a log.csv, or a run directory containing one) with the one log reader, the
// plots' too (base/log_reader.h: a header, rows of finite numbers, time increasing, a cap on
// the rows). Throws Error naming the file, line and column for what that reader refuses, a
// missing required column, or fewer than two rows.
FlightLog ReadFlightLog(const std::filesystem::path& path);

// Checks an in-memory log as ReadFlightLog checks a file (equal lengths, or none for the
// wind's channels; finite required channels, increasing time, at least two rows). Throws
// Error.
void ValidateFlightLog(const FlightLog& log);

// The state at t_s, linearly interpolated between the bracketing rows (clamped at the
// ends). The phase is the logged label of the earlier row, or "" when the log has none: the
// renderer shows what the log says and never guesses an approach's segments from x.
FlightSample SampleAt(const FlightLog& log, double t_s);

}  // namespace vtol::render
