#include "render/ghost.h"

#include <fmt/format.h>

#include <cmath>

#include "render/error.h"
#include "render/overlay.h"

namespace vtol::render {

std::string RunLabel(const std::filesystem::path& log_csv_or_run_dir) {
  std::filesystem::path p = log_csv_or_run_dir.lexically_normal();
  if (p.has_filename() && p.extension() == ".csv") p = p.parent_path();
  if (!p.has_filename()) p = p.parent_path();  // "runs/rigid/" -> "runs/rigid"
  std::string name = p.filename().string();
  if (name.empty() || name == ".") {
    name = std::filesystem::absolute(p).lexically_normal().filename().string();
  }
  return name.empty() ? log_csv_or_run_dir.string() : name;
}

void CheckSharedClock(const FlightLog& solid, const FlightLog& ghost) {
  constexpr double kTolerance_s = 1e-3;
  if (solid.t_s.empty() || ghost.t_s.empty()) throw Error("a compare log has no rows");
  const double a = solid.t_s.front(), b = ghost.t_s.front();
  if (!(std::abs(a - b) <= kTolerance_s)) {
    throw Error(fmt::format(
        "the two logs do not share a clock: {} starts at t = {} s, {} at t = {} s (a compare "
        "video shows both runs at the same t: render two runs of one scene)",
        solid.source, a, ghost.source, b));
  }
}

std::vector<std::string> GhostLegendLines(const FlightSample& solid, const Ghost& ghost) {
  return {
      "solid: " + ghost.solid_label,
      "ghost: " + ghost.ghost_label,
      "ghost \u2212 solid: x " + FormatReading(ghost.sample.x_m - solid.x_m, "{:+.1f} m") + ", h " +
          FormatReading(ghost.sample.h_m - solid.h_m, "{:+.1f} m"),
  };
}

}  // namespace vtol::render
