#include "render/flight_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>

#include "render/error.h"

namespace vtol::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    std::string_view field =
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start);
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) {
      field.remove_prefix(1);
    }
    while (!field.empty() && (field.back() == ' ' || field.back() == '\t')) field.remove_suffix(1);
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"') {
      field = field.substr(1, field.size() - 2);
    }
    fields.push_back(field);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::optional<double> ParseNumber(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// One channel of FlightLog bound to its column name.
struct Channel {
  const char* name;
  std::vector<double>* values;
  bool required;
  int column = -1;
};

}  // namespace

FlightLog ReadFlightLog(const std::filesystem::path& path) {
  std::filesystem::path file = path;
  if (std::filesystem::is_directory(file)) file /= "log.csv";
  std::ifstream in(file);
  if (!in) throw Error("cannot open log '" + file.string() + "': no such file");

  FlightLog log;
  log.source = file.string();
  std::vector<double> z_m;
  std::vector<Channel> channels = {
      {"t_s", &log.t_s, true},
      {"x_m", &log.x_m, true},
      {"theta_deg", &log.theta_deg, true},
      {"h_m", &log.h_m, false},
      {"z_m", &z_m, false},
      {"vx_mps", &log.vx_mps, false},
      {"vz_mps", &log.vz_mps, false},
      {"de_cm", &log.de_cm, false},
      {"dc_cm", &log.dc_cm, false},
      {"hn_m", &log.hn_m, false},
  };
  const auto where = [&](size_t line_number) {
    return log.source + ":" + std::to_string(line_number) + ": ";
  };

  std::string line;
  if (!std::getline(in, line)) throw Error(where(1) + "empty log (no header line)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string_view> header = SplitFields(line);
  int phase_column = -1;
  for (size_t c = 0; c < header.size(); ++c) {
    for (Channel& channel : channels) {
      if (header[c] == channel.name) channel.column = static_cast<int>(c);
    }
    if (header[c] == "phase") phase_column = static_cast<int>(c);
  }
  for (const Channel& channel : channels) {
    if (channel.required && channel.column < 0) {
      throw Error(where(1) + "missing required column '" + channel.name + "'");
    }
  }
  const bool has_h = channels[3].column >= 0;
  if (!has_h && channels[4].column < 0) {
    throw Error(where(1) + "missing required column 'h_m' (or 'z_m')");
  }

  size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.size() != header.size()) {
      throw Error(where(line_number) + "expected " + std::to_string(header.size()) +
                  " fields, found " + std::to_string(fields.size()));
    }
    for (Channel& channel : channels) {
      if (channel.column < 0) continue;
      const std::string_view text = fields[static_cast<size_t>(channel.column)];
      const std::optional<double> value = ParseNumber(text);
      if (!value || !std::isfinite(*value)) {
        throw Error(where(line_number) + "column '" + channel.name + "': '" + std::string(text) +
                    "' is not a finite number");
      }
      channel.values->push_back(*value);
    }
    if (phase_column >= 0) log.phase.emplace_back(fields[static_cast<size_t>(phase_column)]);
  }
  for (Channel& channel : channels) {
    if (channel.column < 0 && !channel.required) channel.values->assign(log.t_s.size(), kNaN);
  }
  if (!has_h) {
    log.h_m.resize(z_m.size());
    std::transform(z_m.begin(), z_m.end(), log.h_m.begin(), [](double z) { return -z; });
  }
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
  for (const auto& [column, values] : all) {
    if (values->size() != n) {
      throw Error(name + ": column '" + column + "' has " + std::to_string(values->size()) +
                  " rows, t_s has " + std::to_string(n));
    }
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
  s.phase = log.phase.empty() ? DerivePhase(s.x_m) : log.phase[w < 1.0 ? i : i + 1];
  return s;
}

std::string DerivePhase(double x_m) {
  if (x_m < -3000.0) return "level";
  if (x_m < -2600.0) return "transition";
  if (x_m < -600.0) return "glide";
  return "flare";
}

}  // namespace vtol::render
