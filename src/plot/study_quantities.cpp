#include "plot/study_quantities.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "plot/figure.h"
#include "plot/gnuplot_script.h"

namespace vtol::plot {

const std::vector<StudyOutput>& TerminalOutputs() {
  static const std::vector<StudyOutput> outputs = {
      {"terminal.dh_m", "terminal_dh", "Terminal altitude error", "δh_f", "m"},
      {"terminal.dvx_mps", "terminal_dvx", "Terminal downrange velocity error", "δV_{x_f}", "m/s"},
      {"terminal.dvz_mps", "terminal_dvz", "Terminal vertical velocity error", "δV_{z_f}", "m/s"}};
  return outputs;
}

const std::vector<StudyOutput>& TouchdownOutputs() {
  static const std::vector<StudyOutput> outputs = {
      {"touchdown.vz_mps", "touchdown_vz", "Sink rate at touchdown", "V_{z,td}", "m/s"},
      {"touchdown.vx_mps", "touchdown_vx", "Downrange speed at touchdown", "V_{x,td}", "m/s"},
      {"touchdown.x_m", "touchdown_x", "Touchdown point on the runway", "x_{td}", "m"}};
  return outputs;
}

std::string StudyTitle(const StudyFiles& study) {
  return fmt::format("{} — {} case{}", EscapeEnhanced(study.spec_name), study.cases,
                     study.cases == 1 ? "" : "s");
}

bool HasTouchdowns(const StudyFiles& study) {
  const auto it = study.stats.find("touchdown.x_m");
  return it != study.stats.end() && it->second.n > 0;
}

std::string AxisLabel(const StudyOutput& output) {
  return fmt::format("{} [{}]", output.symbol, output.unit);
}

std::string KeyUnit(const std::string& key) {
  // Longest suffix first: "_per_s" before "_s".
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"_per_s", "1/s"}, {"_mps", "m/s"}, {"_dps", "deg/s"}, {"_deg", "deg"},
      {"_kg", "kg"},     {"_m", "m"},     {"_s", "s"},       {"_N", "N"}};
  for (const auto& [suffix, unit] : units) {
    if (key.size() > suffix.size() && key.ends_with(suffix)) return unit;
  }
  return "";
}

std::string KeyAxisLabel(const std::string& key) {
  const std::string unit = KeyUnit(key);
  return EscapeEnhanced(key) + (unit.empty() ? "" : " [" + unit + "]");
}

std::string KeyValueLabel(const std::string& key, double value) {
  const std::string unit = KeyUnit(key);
  return fmt::format("{} = {}{}", EscapeEnhanced(key), value, unit.empty() ? "" : " " + unit);
}

std::string SignedAtScale(double value, double scale) {
  const int digits =
      scale > 0 && std::isfinite(scale) ? 2 - static_cast<int>(std::floor(std::log10(scale))) : 3;
  return SignedFixed(value, std::clamp(digits, 0, 6));
}

std::string MagnitudeAtScale(double value, double scale) {
  return SignedAtScale(std::abs(value), scale).substr(1);
}

}  // namespace vtol::plot
