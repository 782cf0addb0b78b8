#include "io/scene_schema.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <utility>

#include "base/input_error.h"
#include "guidance/nominal_trajectory.h"

namespace vtol::io {
namespace {

using base::Closed;
using base::OpenClosed;
using S = sim::SceneDef;

// [vehicle.GROUP] KEY: each number of the vehicle file (sim/vehicle_keys.h) as an optional
// scene key, "vehicle.fcs.k_vz", in the vehicle file's order.
template <std::size_t... I>
void AddVehicleKeys(std::vector<SceneNumber>& keys, std::index_sequence<I...>) {
  static const std::array<std::string, sizeof...(I)> sections = {
      ("vehicle." + std::string(sim::VehicleNumbers()[I].group))...};
  (keys.push_back({sections[I], sim::VehicleNumbers()[I].key, sim::VehicleNumbers()[I].range,
                   nullptr, [](S& d) { return &d.vehicle.set[I]; }}),
   ...);
}

}  // namespace

std::string SceneNumber::Name() const {
  return std::string(section) + "." + std::string(key);
}

std::optional<double> SceneNumber::Get(const sim::SceneDef& scene) const {
  auto& s = const_cast<sim::SceneDef&>(scene);  // the accessors only point into it
  return value ? std::optional<double>(*value(s)) : *optional(s);
}

const std::vector<SceneNumber>& SceneNumbers() {
  // The ranges: what the models are valid for (docs/SCENES.md gives the reasons).
  static const std::vector<SceneNumber> keys = [] {
    std::vector<SceneNumber> k = {
        {"initial", "altitude_offset_m", Closed(-240, 1000),
         [](S& d) { return &d.initial.altitude_offset_m; }},
        {"initial", "vx_offset_mps", Closed(-20, 40),
         [](S& d) { return &d.initial.vx_offset_mps; }},
        {"initial", "vz_offset_mps", Closed(-20, 20),
         [](S& d) { return &d.initial.vz_offset_mps; }},
        {"initial", "mass_factor", Closed(0.5, 1.5), [](S& d) { return &d.initial.mass_factor; }},
        {"wind", "wx_mps", Closed(-40, 40), [](S& d) { return &d.wind.wx_mps; }},
        {"wind", "wz_mps", Closed(-20, 20), [](S& d) { return &d.wind.wz_mps; }},
        {"wind", "wx_shear_per_s", Closed(-0.1, 0.1), [](S& d) { return &d.wind.wx_shear_per_s; }},
        {"turbulence", "w20_mps", Closed(0, 60), nullptr,
         [](S& d) { return &d.turbulence.w20_mps; }},
        {"turbulence", "sigma_u_mps", Closed(0, 20), nullptr,
         [](S& d) { return &d.turbulence.sigma_u_mps; }},
        {"turbulence", "sigma_w_mps", Closed(0, 20), nullptr,
         [](S& d) { return &d.turbulence.sigma_w_mps; }},
        {"turbulence", "scale_u_m", Closed(1, 1e4), nullptr,
         [](S& d) { return &d.turbulence.scale_u_m; }},
        {"turbulence", "scale_w_m", Closed(1, 1e4), nullptr,
         [](S& d) { return &d.turbulence.scale_w_m; }},
        {"turbulence", "min_speed_mps", Closed(0.1, 50),
         [](S& d) { return &d.turbulence.min_speed_mps; }},
        {"turbulence", "seed", Closed(0, kMaxSeed), [](S& d) { return &d.turbulence.seed; },
         nullptr, true},
        {"navigation", "x_bias_m", Closed(-1000, 1000), [](S& d) { return &d.navigation.x.bias; }},
        {"navigation", "x_noise_m", Closed(0, 1000), [](S& d) { return &d.navigation.x.noise_sd; }},
        {"navigation", "x_drift_m", Closed(0, 1000), [](S& d) { return &d.navigation.x.drift_sd; }},
        {"navigation", "x_drift_tau_s", OpenClosed(0, 1e5),
         [](S& d) { return &d.navigation.x.drift_tau_s; }},
        {"navigation", "h_bias_m", Closed(-100, 100), [](S& d) { return &d.navigation.h.bias; }},
        {"navigation", "h_noise_m", Closed(0, 100), [](S& d) { return &d.navigation.h.noise_sd; }},
        {"navigation", "h_drift_m", Closed(0, 100), [](S& d) { return &d.navigation.h.drift_sd; }},
        {"navigation", "h_drift_tau_s", OpenClosed(0, 1e5),
         [](S& d) { return &d.navigation.h.drift_tau_s; }},
        {"navigation", "vx_bias_mps", Closed(-10, 10), [](S& d) { return &d.navigation.vx.bias; }},
        {"navigation", "vx_noise_mps", Closed(0, 10),
         [](S& d) { return &d.navigation.vx.noise_sd; }},
        {"navigation", "vx_drift_mps", Closed(0, 10),
         [](S& d) { return &d.navigation.vx.drift_sd; }},
        {"navigation", "vx_drift_tau_s", OpenClosed(0, 1e5),
         [](S& d) { return &d.navigation.vx.drift_tau_s; }},
        {"navigation", "vz_bias_mps", Closed(-10, 10), [](S& d) { return &d.navigation.vz.bias; }},
        {"navigation", "vz_noise_mps", Closed(0, 10),
         [](S& d) { return &d.navigation.vz.noise_sd; }},
        {"navigation", "vz_drift_mps", Closed(0, 10),
         [](S& d) { return &d.navigation.vz.drift_sd; }},
        {"navigation", "vz_drift_tau_s", OpenClosed(0, 1e5),
         [](S& d) { return &d.navigation.vz.drift_tau_s; }},
        {"navigation", "noise_hz", Closed(1e-3, 1000), [](S& d) { return &d.navigation.noise_hz; }},
        {"navigation", "delay_s", Closed(0, 5), [](S& d) { return &d.navigation.delay_s; }},
        {"navigation", "seed", Closed(0, kMaxSeed), [](S& d) { return &d.navigation.seed; },
         nullptr, true},
        {"guidance", "dz_f_m", OpenClosed(0, 1e3), nullptr,
         [](S& d) { return &d.guidance.dz_f_m; }},
        {"guidance", "dz_0_m", OpenClosed(0, 1e12), nullptr,
         [](S& d) { return &d.guidance.dz_0_m; }},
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
        {"nominal", "start_x_m", Closed(-20000, -1000), [](S& d) { return &d.nominal.start_x_m; }},
        {"nominal", "start_h_m", Closed(20, 1000), [](S& d) { return &d.nominal.start_h_m; }},
        {"nominal", "cruise_vx_mps", Closed(5, 70), [](S& d) { return &d.nominal.cruise_vx_mps; }},
        {"nominal", "transition_start_x_m", Closed(-20000, -500),
         [](S& d) { return &d.nominal.transition_start_x_m; }},
        {"nominal", "transition_end_x_m", Closed(-20000, -300),
         [](S& d) { return &d.nominal.transition_end_x_m; }},
        {"nominal", "glide_vz_mps", OpenClosed(0, 7.62),
         [](S& d) { return &d.nominal.glide_vz_mps; }},
        {"nominal", "glide_path_deg", OpenClosed(0, 20), nullptr,
         [](S& d) { return &d.glide_path_deg; }},
        {"nominal", "flare_start_h_m", OpenClosed(2, 300),
         [](S& d) { return &d.nominal.flare_start_h_m; }},
        {"nominal", "hold_vx_mps", Closed(1, 20), [](S& d) { return &d.nominal.hold_vx_mps; }},
        {"nominal", "hold_s", Closed(0, 60), [](S& d) { return &d.nominal.hold_s; }},
        {"nominal", "hover_s", Closed(0, 600), [](S& d) { return &d.nominal.hover_s; }},
        {"nominal", "descent_vz_mps", Closed(0.05, 1.2),
         [](S& d) { return &d.nominal.descent_vz_mps; }},
        {"nominal", "flare_end_h_m", OpenClosed(1, 299),
         [](S& d) { return &d.nominal.flare_end_h_m; }},
        {"nominal", "flare_decel_mps2", Closed(0.05, 3),
         [](S& d) { return &d.nominal.flare_decel_mps2; }},
        {"nominal", "decel_ramp_s", Closed(0.5, 30), [](S& d) { return &d.nominal.decel_ramp_s; }},
        {"sim", "lag_time_constant_s", OpenClosed(0, 10),
         [](S& d) { return &d.sim.lag_time_constant_s; }},
        {"sim", "dt_s", OpenClosed(0, 0.1), [](S& d) { return &d.sim.dt_s; }},
        {"sim", "stop_x_m", Closed(-20000, -100), [](S& d) { return &d.sim.stop_x_m; }},
        {"sim", "max_time_s", OpenClosed(0, 3600), [](S& d) { return &d.sim.max_time_s; }},
    };
    AddVehicleKeys(k, std::make_index_sequence<sim::kVehicleNumberCount>());
    return k;
  }();
  return keys;
}

const std::vector<GustNumber>& GustNumbers() {
  static const std::vector<GustNumber> keys = {
      {"start_x_m", Closed(-1e5, 1e5)},   {"start_t_s", Closed(0, 3600)},
      {"length_m", OpenClosed(0, 1e5)},   {"duration_s", OpenClosed(0, 3600)},
      {"amplitude_mps", Closed(-30, 30)},
  };
  return keys;
}

std::size_t GustNumberOf(std::string_view key) {
  if (key.substr(0, 5) != "gust.") return 0;
  const auto dot = key.find('.', 5);
  if (dot == std::string_view::npos || dot == 5 || dot > 11 || key[5] == '0' ||
      dot + 1 == key.size()) {
    return 0;
  }
  std::size_t n = 0;
  for (std::size_t i = 5; i < dot; ++i) {
    if (key[i] < '0' || key[i] > '9') return 0;
    n = n * 10 + static_cast<std::size_t>(key[i] - '0');
  }
  return n;
}

bool IsNumericSceneKey(std::string_view name) {
  for (const SceneNumber& k : SceneNumbers()) {
    if (k.Name() == name) return true;
  }
  if (!GustNumberOf(name)) return false;
  const std::string_view key = name.substr(name.find('.', 5) + 1);
  for (const GustNumber& g : GustNumbers()) {
    if (g.key == key) return true;
  }
  return false;
}

std::optional<SceneProblem> FindConsistencyProblem(const sim::SceneDef& scene) {
  std::vector<std::string> nominal_keys;
  for (const SceneNumber& k : SceneNumbers()) {
    if (k.section == "nominal") nominal_keys.push_back(k.Name());
  }
  std::optional<guidance::NominalTrajectory> nominal;
  try {
    nominal.emplace(scene.nominal);
  } catch (const InputError& e) {
    // Each value is in range, but together they admit no path.
    return SceneProblem{nominal_keys, e.what()};
  }
  const guidance::NominalParams& p = scene.nominal;
  if (scene.glide_path_deg &&
      std::abs(p.glide_vz_mps - p.cruise_vx_mps * std::tan(*scene.glide_path_deg * M_PI / 180)) >
          1e-9 * p.glide_vz_mps) {
    return SceneProblem{{"nominal.glide_path_deg", "nominal.glide_vz_mps"},
                        "give the glide path as an angle or as a descent rate, not both"};
  }
  if (scene.guidance.schedule == sim::SceneDef::Guidance::Schedule::kTable3 &&
      !guidance::IsReportApproach(p)) {
    return SceneProblem{
        {"guidance.schedule", "nominal.start_x_m", "nominal.start_h_m", "nominal.cruise_vx_mps",
         "nominal.transition_start_x_m", "nominal.transition_end_x_m", "nominal.glide_vz_mps",
         "nominal.glide_path_deg", "nominal.flare_start_h_m"},
        "TR-64's Table 3 was computed along the report's approach, not this one: "
        "leave out guidance.schedule (a nominal of its own flies the synthesized "
        "schedule) or set it to \"synthesized\""};
  }
  const double flare_x = nominal->FlareStartX();
  if (!(scene.sim.stop_x_m > p.start_x_m && scene.sim.stop_x_m <= flare_x)) {
    return SceneProblem{{"sim.stop_x_m", "nominal.start_x_m"},
                        fmt::format("stop_x_m = {} m must lie after the nominal's start ({} m) "
                                    "and no later than its flare start ({:.1f} m)",
                                    scene.sim.stop_x_m, p.start_x_m, flare_x)};
  }
  const sim::TurbulenceDef& t = scene.turbulence;
  if (t.intensity && t.w20_mps) {
    return SceneProblem{{"turbulence.intensity", "turbulence.w20_mps"},
                        "give the turbulence's W20 by name or in m/s, not both"};
  }
  if (t.On() && !t.intensity && !t.w20_mps && !(t.sigma_u_mps && t.sigma_w_mps)) {
    return SceneProblem{{"turbulence.model", "turbulence.intensity", "turbulence.w20_mps"},
                        "turbulence needs its intensity: intensity = \"light\", \"moderate\" "
                        "or \"severe\", or w20_mps, or both sigma_u_mps and sigma_w_mps"};
  }
  const sim::NavigationDef& n = scene.navigation;
  const double dt = scene.sim.dt_s;
  if (n.noise_hz * dt > 1 + 1e-9) {
    return SceneProblem{{"navigation.noise_hz", "sim.dt_s"},
                        fmt::format("noise_hz = {} samples more than once a step of {} s; at "
                                    "most 1 / dt_s = {}",
                                    n.noise_hz, dt, 1 / dt)};
  }
  if (std::abs(n.delay_s / dt - std::round(n.delay_s / dt)) > 1e-6) {
    return SceneProblem{
        {"navigation.delay_s", "sim.dt_s"},
        fmt::format("delay_s = {} s is not a whole number of steps of {} s", n.delay_s, dt)};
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
    if (k.whole && *v != std::floor(*v)) {
      throw InputError(origin, 0, fmt::format("'{}' = {} must be a whole number", k.Name(), *v));
    }
  }
  if (const auto problem = FindConsistencyProblem(scene)) {
    std::string keys;
    for (const std::string& key : problem->keys) keys += (keys.empty() ? "" : ", ") + key;
    throw InputError(origin, 0, fmt::format("'{}': {}", keys, problem->reason));
  }
}

}  // namespace vtol::io
