#include "io/scene_schema.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "base/input_error.h"
#include "guidance/nominal_trajectory.h"

namespace vtol::io {
namespace {

constexpr Range Closed(double lo, double hi) {
  return {lo, hi, false, false};
}
constexpr Range OpenClosed(double lo, double hi) {
  return {lo, hi, true, false};
}

using S = sim::SceneDef;

}  // namespace

std::string Range::Text() const {
  std::ostringstream s;
  s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return s.str();
}

std::string SceneNumber::Name() const {
  return std::string(section) + "." + std::string(key);
}

std::optional<double> SceneNumber::Get(const sim::SceneDef& scene) const {
  auto& s = const_cast<sim::SceneDef&>(scene);  // the accessors only point into it
  return value ? std::optional<double>(*value(s)) : *optional(s);
}

const std::vector<SceneNumber>& SceneNumbers() {
  // The ranges: what the models are valid for (docs/SCENES.md gives the reasons).
  static const std::vector<SceneNumber> keys = {
      {"initial", "altitude_offset_m", Closed(-240, 1000),
       [](S& d) { return &d.initial.altitude_offset_m; }},
      {"initial", "vx_offset_mps", Closed(-20, 40), [](S& d) { return &d.initial.vx_offset_mps; }},
      {"initial", "vz_offset_mps", Closed(-20, 20), [](S& d) { return &d.initial.vz_offset_mps; }},
      {"initial", "mass_factor", Closed(0.5, 1.5), [](S& d) { return &d.initial.mass_factor; }},
      {"wind", "wx_mps", Closed(-40, 40), [](S& d) { return &d.wind.wx_mps; }},
      {"wind", "wz_mps", Closed(-20, 20), [](S& d) { return &d.wind.wz_mps; }},
      {"wind", "wx_shear_per_s", Closed(-0.1, 0.1), [](S& d) { return &d.wind.wx_shear_per_s; }},
      {"guidance", "dz_f_m", OpenClosed(0, 1e3), nullptr, [](S& d) { return &d.guidance.dz_f_m; }},
      {"guidance", "dz_0_m", OpenClosed(0, 1e12), nullptr, [](S& d) { return &d.guidance.dz_0_m; }},
      {"guidance", "dvxc_0_mps", OpenClosed(0, 100), nullptr,
       [](S& d) { return &d.guidance.dvxc_0_mps; }},
      {"guidance", "dvzc_0_mps", OpenClosed(0, 100), nullptr,
       [](S& d) { return &d.guidance.dvzc_0_mps; }},
      {"guidance", "terminal_dx_0_m", Closed(0.3, 1e4),
       [](S& d) { return &d.guidance.terminal_x.dp_0_m; }},
      {"guidance", "terminal_dvx_0_mps", Closed(0.02, 2),
       [](S& d) { return &d.guidance.terminal_x.du_0_mps; }},
      {"guidance", "terminal_dx_f_m", Closed(0, 1e4),
       [](S& d) { return &d.guidance.terminal_x.dp_f_m; }},
      {"guidance", "terminal_dz_0_m", Closed(0.3, 1e4),
       [](S& d) { return &d.guidance.terminal_z.dp_0_m; }},
      {"guidance", "terminal_dvz_0_mps", Closed(0.02, 2),
       [](S& d) { return &d.guidance.terminal_z.du_0_mps; }},
      {"guidance", "terminal_dz_f_m", Closed(0, 1e4),
       [](S& d) { return &d.guidance.terminal_z.dp_f_m; }},
      {"guidance", "vxc_min_mps", Closed(-40, 0),
       [](S& d) { return &d.guidance.command_limits.vxc_min_mps; }},
      {"guidance", "vxc_max_mps", Closed(5, 80),
       [](S& d) { return &d.guidance.command_limits.vxc_max_mps; }},
      {"guidance", "vzc_min_mps", Closed(-40, 0),
       [](S& d) { return &d.guidance.command_limits.vzc_min_mps; }},
      {"guidance", "vzc_max_mps", Closed(0.5, 40),
       [](S& d) { return &d.guidance.command_limits.vzc_max_mps; }},
      {"nominal", "hold_s", Closed(0, 60), [](S& d) { return &d.nominal.hold_s; }},
      {"nominal", "hover_s", Closed(0, 600), [](S& d) { return &d.nominal.hover_s; }},
      {"nominal", "descent_vz_mps", Closed(0.05, 1.2),
       [](S& d) { return &d.nominal.descent_vz_mps; }},
      {"nominal", "flare_end_h_m", OpenClosed(1, 29),
       [](S& d) { return &d.nominal.flare_end_h_m; }},
      {"sim", "lag_time_constant_s", OpenClosed(0, 10),
       [](S& d) { return &d.sim.lag_time_constant_s; }},
      {"sim", "dt_s", OpenClosed(0, 0.1), [](S& d) { return &d.sim.dt_s; }},
      {"sim", "stop_x_m", Closed(-3400, -600), [](S& d) { return &d.sim.stop_x_m; }},
      {"sim", "max_time_s", OpenClosed(0, 3600), [](S& d) { return &d.sim.max_time_s; }},
  };
  return keys;
}

std::optional<SceneProblem> FindConsistencyProblem(const sim::SceneDef& scene) {
  try {
    guidance::NominalTrajectory check(scene.nominal);
  } catch (const InputError& e) {
    // Each value is in range, but together they admit no path.
    return SceneProblem{
        {"nominal.hold_s", "nominal.hover_s", "nominal.descent_vz_mps", "nominal.flare_end_h_m"},
        e.what()};
  }
  const double rows = scene.sim.max_time_s / scene.sim.dt_s;
  if (rows > sim::kMaxLogRows) {
    return SceneProblem{{"sim.dt_s", "sim.max_time_s"},
                        fmt::format("max_time_s / dt_s = {:.3g} steps, more than the {:.0f} a "
                                    "run may log: raise dt_s or lower max_time_s",
                                    rows, sim::kMaxLogRows)};
  }
  return std::nullopt;
}

void ValidateScene(const sim::SceneDef& scene, const std::string& origin) {
  for (const SceneNumber& k : SceneNumbers()) {
    const std::optional<double> v = k.Get(scene);
    if (!v) continue;
    if (!std::isfinite(*v)) throw InputError(origin, 0, "'" + k.Name() + "' must be finite");
    if (!k.range.Contains(*v)) {
      throw InputError(origin, 0,
                       fmt::format("'{}' = {} must lie in {}", k.Name(), *v, k.range.Text()));
    }
  }
  if (const auto problem = FindConsistencyProblem(scene)) {
    std::string keys;
    for (const std::string& key : problem->keys) keys += (keys.empty() ? "" : ", ") + key;
    throw InputError(origin, 0, fmt::format("'{}': {}", keys, problem->reason));
  }
}

}  // namespace vtol::io
