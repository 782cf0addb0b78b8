#include "synthetic_log.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/log_schema.h"
#include "render/error.h"

namespace vtol::render {
namespace {

// The nominal altitude profile of TR-64's approach, as a function of range.
double NominalAltitude(double x_m) {
  constexpr double kSlope = 0.1;  // 2.5 m/s descent at 25 m/s
  if (x_m < -3000.0) return 250.0;
  if (x_m < -2600.0) {
    const double s = x_m + 3000.0;  // a parabola blending level flight into the slope
    return 250.0 - 0.5 * kSlope * s * s / 400.0;
  }
  if (x_m < -600.0) return 230.0 - kSlope * (x_m + 2600.0);
  return 30.0 * std::pow(std::max(-x_m, 0.0) / 600.0, 1.5);  // flare
}

// The segment NominalAltitude is in at x_m, named as vtolsim names its phases.
const char* Phase(double x_m) {
  if (x_m < -3000.0) return "level";
  if (x_m < -2600.0) return "transition";
  if (x_m < -600.0) return "glide";
  return "flare";
}

// Row i's field of log.csv's column `name`.
std::string Field(const FlightLog& log, size_t i, std::string_view name) {
  namespace column = base::log_column;
  const std::pair<std::string_view, double> numbers[] = {
      {column::t_s, log.t_s[i]},
      {column::x_m, log.x_m[i]},
      {column::z_m, -log.h_m[i]},
      {column::h_m, log.h_m[i]},
      {column::vx_mps, log.vx_mps[i]},
      {column::vz_mps, log.vz_mps[i]},
      {column::theta_deg, log.theta_deg[i]},
      {column::q_dps, 0.0},
      {column::de_cm, log.de_cm[i]},
      {column::dc_cm, log.dc_cm[i]},
      {column::mass_kg, 8600.0},
      {column::vxc_mps, log.vx_mps[i]},
      {column::vzc_mps, log.vz_mps[i]},
      {column::zn_m, -log.hn_m[i]},
      {column::hn_m, log.hn_m[i]},
      {column::vx_air_mps, log.vx_mps[i]},
      {column::vz_air_mps, log.vz_mps[i]},
      {column::xn_m, log.x_m[i]},
      {column::gear_load_N, 0.0},
      {column::wx_mps, log.wx_mps[i]},
      {column::wz_mps, log.wz_mps[i]},
      {column::gust_x_mps, log.gust_x_mps[i]},
      {column::gust_z_mps, log.gust_z_mps[i]},
      {column::windsock_wx_mps, log.windsock_wx_mps[i]},
      {column::x_nav_m, log.x_m[i]},
      {column::h_nav_m, log.h_m[i]},
      {column::vx_nav_mps, log.vx_mps[i]},
      {column::vz_nav_mps, log.vz_mps[i]},
      {column::vx_beyond_table_mps, 0.0},  // inside the tables
      {column::vz_beyond_table_mps, 0.0}};
  if (name == column::phase) return log.phase[i];
  for (const auto& [number_name, value] : numbers) {
    if (number_name == name) return fmt::format("{}", value);
  }
  throw Error("synthetic log: no value for column '" + std::string(name) + "'");
}

}  // namespace

FlightLog MakeSyntheticApproach(double end_x_m, double dt_s) {
  constexpr double kHeadwind_mps = -4.0;  // steady, at every height
  FlightLog log;
  log.source = "synthetic approach";
  double x = -3500.0;
  for (double t = 0.0; x <= end_x_m + 1e-9; t += dt_s) {
    const double vx =
        x < -600.0 ? 25.0 : std::max(1.5, 25.0 * std::sqrt(std::max(-x, 0.0) / 600.0));
    const double hn = NominalAltitude(x);
    const double fade = std::min(1.0, hn / 30.0);  // the error dies out near the ground
    const double h = std::max(0.0, hn + fade * (3.0 * std::sin(t / 9.0) + 1.2 * std::sin(t / 3.1)));
    const double dh_dt = fade * (3.0 / 9.0 * std::cos(t / 9.0) + 1.2 / 3.1 * std::cos(t / 3.1));
    const double x_next = x + vx * dt_s;
    log.t_s.push_back(t);
    log.x_m.push_back(x);
    log.h_m.push_back(h);
    log.hn_m.push_back(hn);
    log.vx_mps.push_back(vx);
    log.vz_mps.push_back((hn - NominalAltitude(x_next)) / dt_s - dh_dt);
    log.theta_deg.push_back(x < -600.0 ? 1.5 + 1.0 * std::sin(t / 4.0)
                                       : 1.5 + 6.0 * (x + 600.0) / 600.0);
    log.de_cm.push_back(0.4 * std::sin(t / 4.0 + 0.5));
    log.dc_cm.push_back(-0.8 * std::sin(t / 9.0 + 0.3) + (x > -2600.0 ? -1.0 : 0.0));
    const double gust_x = 1.5 * std::sin(t / 2.3), gust_z = 0.5 * std::sin(t / 1.7 + 1.0);
    log.wx_mps.push_back(kHeadwind_mps + gust_x);
    log.wz_mps.push_back(gust_z);
    log.gust_x_mps.push_back(gust_x);
    log.gust_z_mps.push_back(gust_z);
    log.windsock_wx_mps.push_back(kHeadwind_mps);
    log.phase.emplace_back(Phase(x));
    x = x_next;
  }
  return log;
}

void WriteFlightLogCsv(const FlightLog& log, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write '" + path.string() + "'");
  out << fmt::format("{}\n", fmt::join(base::kLogColumns, ","));
  std::vector<std::string> fields;
  for (size_t i = 0; i < log.size(); ++i) {
    fields.clear();
    for (const std::string_view name : base::kLogColumns) fields.push_back(Field(log, i, name));
    out << fmt::format("{}\n", fmt::join(fields, ","));
  }
  if (!out) throw Error("cannot write '" + path.string() + "'");
}

}  // namespace vtol::render
