// What a study keeps of each case: its row of cases.csv (the figures of its summary) and its
// row of stations.csv (its errors to the nominal at fixed range stations, for the envelope).
// Both are formatted here alone, so a case re-flown alone prints the same bytes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/run.h"
#include "study/spec.h"

namespace vtol::study {

// cases.csv's columns: case, each grid and varied key as the spec names it, status, then the
// outputs named as summary.json's keys joined by dots.
std::vector<std::string> CasesCsvColumns(const StudySpec& spec);
// The outputs alone, after status; touchdown.outcome is the one that is text.
const std::vector<std::string>& OutputColumns();
inline constexpr const char* kOutcomeColumn = "touchdown.outcome";

// The case's row, newline-terminated; `result` is null for a case that was not flown
// (status "invalid" or "error"). Numbers in shortest round-trip form; empty where the case has no
// such output (no terminal state, no touchdown).
std::string CaseRow(std::uint64_t case_index, const std::vector<CaseValue>& values,
                    const std::string& status, const sim::RunResult* result);

// The range stations of the envelope: every spec.envelope_step_m from the schedule's first
// point to the end of the approach it guides (the stop range of a start-flare run, the
// schedule's last point for one flown to touchdown), that end included.
std::vector<double> EnvelopeStations(const guidance::GuidanceSchedule& schedule,
                                     const sim::SceneDef& base, double step_m);

// The errors to the nominal sampled at each station, in this order.
inline constexpr std::array<const char*, 3> kStationErrors = {"dh_m", "dvx_mps", "dvz_mps"};

// stations.csv's columns: case, then "dh_m@X", "dvx_mps@X", "dvz_mps@X" for each station X.
std::vector<std::string> StationsCsvColumns(const std::vector<double>& stations_m);

// The case's row: h - h_n, V_x - V_xn, V_z - V_zn (the case's own schedule) at each station
// (RunResult::at_stations, flown with RunOptions::stations_x_m = stations_m); empty where
// the case never got there (or was not flown). Millimetre precision: the envelope is a
// picture, not a terminal figure.
std::string StationsRow(std::uint64_t case_index, const std::vector<double>& stations_m,
                        const sim::RunResult* result);

}  // namespace vtol::study
