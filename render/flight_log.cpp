#include "render/flight_log.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>

#include "base/input_error.h"
#include "base/log_reader.h"
#include "base/log_schema.h"
#include "render/error.h"

namespace vtol::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One channel of FlightLog bound to its log.csv column.
struct Channel {
  std::string_view name;
  std::vector<double>* values;
  bool required;
};

// The channels the renderer draws, moved out of the log as the one log reader read it
// (base/log_reader.h: every number finite, time increasing); the other columns are left.
FlightLog FromColumns(base::LogColumns columns) {
  namespace column = base::log_column;
  FlightLog log;
  log.source = columns.path.string();
  std::vector<double> z_m;
  const Channel channels[] = {
      {column::t_s, &log.t_s, true},
      {column::x_m, &log.x_m, true},
      {column::theta_deg, &log.theta_deg, true},
      {column::h_m, &log.h_m, false},
      {column::z_m, &z_m, false},
      {column::vx_mps, &log.vx_mps, false},
      {column::vz_mps, &log.vz_mps, false},
      {column::de_cm, &log.de_cm, false},
      {column::dc_cm, &log.dc_cm, false},
      {column::hn_m, &log.hn_m, false},
      {column::wx_mps, &log.wx_mps, false},
      {column::wz_mps, &log.wz_mps, false},
      {column::gust_x_mps, &log.gust_x_mps, false},
      {column::gust_z_mps, &log.gust_z_mps, false},
      {column::windsock_wx_mps, &log.windsock_wx_mps, false},
      {column::vx_air_mps, &log.vx_air_mps, false},
      {column::vz_air_mps, &log.vz_air_mps, false},
      {column::vx_beyond_table_mps, &log.vx_beyond_table_mps, false},
      {column::vz_beyond_table_mps, &log.vz_beyond_table_mps, false},
  };
  const bool has_h = columns.Find(column::h_m).has_value();
  if (!has_h && !columns.Find(column::z_m)) {
    throw Error(log.source + ":1: missing required column 'h_m' (or 'z_m')");
  }
  for (const Channel& channel : channels) {
    if (const std::optional<std::size_t> c = columns.Find(channel.name)) {
      *channel.values = std::move(columns.numbers[*c]);
    } else if (channel.required) {
      throw Error(log.source + ":1: missing required column '" + std::string(channel.name) + "'");
    } else {
      channel.values->assign(columns.rows, kNaN);
    }
  }
  if (!has_h) {
    log.h_m.resize(z_m.size());
    std::transform(z_m.begin(), z_m.end(), log.h_m.begin(), [](double z) { return -z; });
  }
  log.phase = std::move(columns.phase);
  return log;
}

}  // namespace

FlightLog ReadFlightLog(const std::filesystem::path& path) {
  base::LogColumns columns;
  try {
    columns = base::ReadLog(path);
  } catch (const InputError& e) {
    // The reader's message (file, line, column) as the renderer's one error type.
    throw Error(e.what());
  }
  FlightLog log = FromColumns(std::move(columns));
  ValidateFlightLog(log);
  return log;
}

void ValidateFlightLog(const FlightLog& log) {
  const std::string name = log.source.empty() ? std::string("flight log") : log.source;
  const size_t n = log.t_s.size();
  if (n < 2) throw Error(name + ": needs at least two data rows, has " + std::to_string(n));
  const std::pair<const char*, const std::vector<double>*> all[] = {
      {"x_m", &log.x_m},       {"h_m", &log.h_m},       {"theta_deg", &log.theta_deg},
      {"vx_mps", &log.vx_mps}, {"vz_mps", &log.vz_mps}, {"de_cm", &log.de_cm},
      {"dc_cm", &log.dc_cm},   {"hn_m", &log.hn_m}};
  const auto check_rows = [&](const char* column, const std::vector<double>& values) {
    if (values.size() != n) {
      throw Error(name + ": column '" + column + "' has " + std::to_string(values.size()) +
                  " rows, t_s has " + std::to_string(n));
    }
  };
  for (const auto& [column, values] : all) check_rows(column, *values);
  // The wind and the tables' envelope may be left empty by a caller that fills a log in
  // memory without them.
  const std::pair<const char*, const std::vector<double>*> may_be_empty[] = {
      {"wx_mps", &log.wx_mps},
      {"wz_mps", &log.wz_mps},
      {"gust_x_mps", &log.gust_x_mps},
      {"gust_z_mps", &log.gust_z_mps},
      {"windsock_wx_mps", &log.windsock_wx_mps},
      {"vx_air_mps", &log.vx_air_mps},
      {"vz_air_mps", &log.vz_air_mps},
      {"vx_beyond_table_mps", &log.vx_beyond_table_mps},
      {"vz_beyond_table_mps", &log.vz_beyond_table_mps}};
  for (const auto& [column, values] : may_be_empty) {
    if (!values->empty()) check_rows(column, *values);
  }
  if (!log.phase.empty() && log.phase.size() != n) {
    throw Error(name + ": column 'phase' has the wrong number of rows");
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(log.t_s[i]) || !std::isfinite(log.x_m[i]) || !std::isfinite(log.h_m[i]) ||
        !std::isfinite(log.theta_deg[i])) {
      throw Error(name + ": non-finite t_s, x_m, h_m or theta_deg at data row " +
                  std::to_string(i + 1));
    }
    if (i > 0 && !(log.t_s[i] > log.t_s[i - 1])) {
      throw Error(name + ": time t_s is not increasing at data row " + std::to_string(i + 1));
    }
  }
}

FlightSample SampleAt(const FlightLog& log, double t_s) {
  const size_t n = log.size();
  // Index of the row at or before t_s, so that rows i and i+1 bracket it.
  const auto upper = std::upper_bound(log.t_s.begin(), log.t_s.end(), t_s);
  size_t i = upper == log.t_s.begin() ? 0 : static_cast<size_t>(upper - log.t_s.begin()) - 1;
  i = std::min(i, n - 2);
  const double span_s = log.t_s[i + 1] - log.t_s[i];
  const double w = std::clamp((t_s - log.t_s[i]) / span_s, 0.0, 1.0);
  const auto lerp = [&](const std::vector<double>& v) { return v[i] + w * (v[i + 1] - v[i]); };
  // An optional channel a log in memory may leave empty.
  const auto lerp_or_nan = [&](const std::vector<double>& v) {
    return v.size() == n ? lerp(v) : std::numeric_limits<double>::quiet_NaN();
  };

  FlightSample s;
  s.t_s = lerp(log.t_s);
  s.x_m = lerp(log.x_m);
  s.h_m = lerp(log.h_m);
  s.theta_deg = lerp(log.theta_deg);
  s.vx_mps = lerp(log.vx_mps);
  s.vz_mps = lerp(log.vz_mps);
  s.de_cm = lerp(log.de_cm);
  s.dc_cm = lerp(log.dc_cm);
  s.hn_m = lerp(log.hn_m);
  s.wx_mps = lerp_or_nan(log.wx_mps);
  s.wz_mps = lerp_or_nan(log.wz_mps);
  s.gust_x_mps = lerp_or_nan(log.gust_x_mps);
  s.gust_z_mps = lerp_or_nan(log.gust_z_mps);
  s.windsock_wx_mps = lerp_or_nan(log.windsock_wx_mps);
  s.vx_air_mps = lerp_or_nan(log.vx_air_mps);
  s.vz_air_mps = lerp_or_nan(log.vz_air_mps);
  s.vx_beyond_table_mps = lerp_or_nan(log.vx_beyond_table_mps);
  s.vz_beyond_table_mps = lerp_or_nan(log.vz_beyond_table_mps);
  if (!log.phase.empty()) s.phase = log.phase[w < 1.0 ? i : i + 1];
  return s;
}

}  // namespace vtol::render
