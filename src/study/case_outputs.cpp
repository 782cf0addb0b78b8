#include "study/case_outputs.h"

#include <fmt/format.h>

#include <cmath>

#include "base/units.h"

namespace vtol::study {

const std::vector<std::string>& OutputColumns() {
  static const std::vector<std::string> columns = {
      "terminal.dh_m",
      "terminal.dvx_mps",
      "terminal.dvz_mps",
      "touchdown.x_m",
      "touchdown.vz_mps",
      "touchdown.vx_mps",
      "touchdown.theta_deg",
      "touchdown.peak_gear_load_N",
      kOutcomeColumn,
      "limits.collective_min_s",
      "limits.collective_max_s",
      "limits.longitudinal_min_s",
      "limits.longitudinal_max_s",
      "flying_qualities.airborne.theta_max_deg",
      "flying_qualities.airborne.theta_off_trim_max_deg",
      "flying_qualities.airborne.ax_max_g",
      "envelope.seconds_beyond_tolerance",
      "fuel_burned_kg",
      "steps"};
  return columns;
}

std::vector<std::string> CasesCsvColumns(const StudySpec& spec) {
  std::vector<std::string> columns = {"case"};
  for (const GridKey& g : spec.grid) columns.push_back(g.key);
  for (const VariedKey& v : spec.vary) columns.push_back(v.key);
  columns.push_back("status");
  for (const std::string& c : OutputColumns()) columns.push_back(c);
  return columns;
}

std::string CaseRow(std::uint64_t case_index, const std::vector<CaseValue>& values,
                    const std::string& status, const sim::RunResult* r) {
  std::string row = fmt::format("{}", case_index);
  for (const CaseValue& v : values) row += fmt::format(",{}", v.value);
  row += "," + status;
  if (r && r->passed_stop_x) {
    const auto& e = r->terminal.errors;
    row += fmt::format(",{},{},{}", e.dh_m, e.dvx_mps, e.dvz_mps);
  } else {
    row += ",,,";
  }
  if (r && r->touchdown) {
    const auto& t = *r->touchdown;
    row += fmt::format(",{},{},{},{},{},{}", t.x_m, t.vz_mps, t.vx_mps, t.theta_deg,
                       t.peak_gear_load_N, sim::ToString(t.outcome));
  } else {
    row += ",,,,,,";
  }
  if (r) {
    const auto& l = r->limits;
    const sim::PhaseQualities fq = sim::AirborneQualities(r->flying_qualities);
    row += fmt::format(",{},{},{},{},{},{},{},{},{},{}", l.collective_min_s, l.collective_max_s,
                       l.longitudinal_min_s, l.longitudinal_max_s, fq.theta_max_deg,
                       fq.theta_off_trim_max_deg, fq.ax_max_mps2 / units::kGravity_mps2,
                       r->envelope.seconds_beyond_tolerance, r->fuel_burned_kg, r->steps);
  } else {
    row += ",,,,,,,,,,";
  }
  return row + "\n";
}

std::vector<double> EnvelopeStations(const guidance::GuidanceSchedule& schedule,
                                     const sim::SceneDef& base, double step_m) {
  const double end = base.sim.stop == sim::SceneDef::Sim::Stop::kStartFlare
                         ? std::min(base.sim.stop_x_m, schedule.last_x_m())
                         : schedule.last_x_m();
  std::vector<double> stations;
  // Counted, not accumulated, so that every station is the same double on every machine.
  for (int i = 0;; ++i) {
    const double x = schedule.first_x_m() + step_m * i;
    if (x >= end - 1e-9 * step_m) break;
    stations.push_back(x);
  }
  stations.push_back(end);
  return stations;
}

std::vector<std::string> StationsCsvColumns(const std::vector<double>& stations_m) {
  std::vector<std::string> columns = {"case"};
  for (const double x : stations_m) {
    for (const char* error : kStationErrors) columns.push_back(fmt::format("{}@{}", error, x));
  }
  return columns;
}

std::string StationsRow(std::uint64_t case_index, const std::vector<double>& stations_m,
                        const sim::RunResult* r) {
  std::string row = fmt::format("{}", case_index);
  for (std::size_t k = 0; k < stations_m.size(); ++k) {
    if (!r || k >= r->at_stations.size()) {
      row += ",,,";
      continue;
    }
    const sim::LogRow& at = r->at_stations[k];
    const guidance::GuidancePoint n = r->schedule.At(stations_m[k]);
    const double dh = at.h_m + n.zn_m;  // h_n = -z_n
    const double dvx = at.vx_mps - n.vxcn_mps;
    const double dvz = at.vz_mps - n.vzcn_mps;
    if (std::isfinite(dh) && std::isfinite(dvx) && std::isfinite(dvz)) {
      row += fmt::format(",{:.3f},{:.3f},{:.3f}", dh, dvx, dvz);
    } else {
      row += ",,,";
    }
  }
  return row + "\n";
}

}  // namespace vtol::study
