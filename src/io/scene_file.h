// Reads a scene TOML file into a validated sim::SceneDef. Keys (all optional, defaults in
// sim/scene.h; docs/SCENES.md lists them with ranges):
//   name, description, run
//   [initial] altitude_offset_m, vx_offset_mps, vz_offset_mps, mass_factor
//   [wind]    wx_mps, wz_mps, wx_shear_per_s
//   [aero]    trim_velocity = "inertial" | "air", trim_force_mass = "reference" | "current"
//   [guidance] schedule = "table3" | "synthesized", dz_f_m, dz_0_m, dvxc_0_mps, dvzc_0_mps,
//             terminal_dx_0_m, terminal_dvx_0_mps, terminal_dx_f_m, (and dz/dvz likewise),
//             vxc_min_mps, vxc_max_mps, vzc_min_mps, vzc_max_mps
//   [wind] profile_h_m, profile_x_m, profile_wx_mps, profile_wz_mps; [[gust]] axis, start_x_m
//             with length_m or start_t_s with duration_s, amplitude_mps
//   [turbulence] model, intensity, w20_mps, sigma_u/w_mps, scale_u/w_m, seed, min_speed_mps
//   [navigation] x/h/vx/vz _bias, _noise, _drift, _drift_tau_s; noise_hz, delay_s, seed
//   [nominal] start_x_m, start_h_m, cruise_vx_mps, transition_start_x_m, transition_end_x_m,
//             glide_vz_mps or glide_path_deg, flare_start_h_m, hold_vx_mps, hold_s,
//             hover_s, descent_vz_mps, flare_end_h_m
//   [sim]     stop = "start-flare" | "touchdown", model = "rigid" | "point-mass" |
//   "point-mass-lag", lag_time_constant_s,
//             dt_s, stop_x_m, max_time_s
//   [expect]  dh_m, dvx_mps, dvz_mps   (all three or none)
// An unknown key or table, a non-numeric or non-finite number, or a value out of range
// throws InputError naming the file, the line and the key.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scene.h"

namespace vtol::io {

// A "KEY=VALUE" override with the file's dotted key, and what a message calls it: the
// option that gave it ("--set initial.mass_factor=1.1", "--dt 0.001").
struct SceneSetting {
  std::string key_value;
  std::string origin;
};
// Each --set KEY=VALUE as a setting of that origin.
std::vector<SceneSetting> SetOptions(const std::vector<std::string>& settings);

// `settings` are "KEY=VALUE" overrides with the file's dotted keys (--set), applied as if
// the file had them and checked as its own keys are; an error names the setting. A later
// setting of a key wins over an earlier one.
sim::SceneDef LoadScene(const std::filesystem::path& path,
                        const std::vector<std::string>& settings = {});
// The same with settings of other origins (SetOptions for --set).
sim::SceneDef LoadSceneWith(const std::filesystem::path& path,
                            const std::vector<SceneSetting>& settings);

// A numeric key as the reader checks it: its default (none for the optional Table 2
// overrides) and the interval it must lie in.
struct SceneKey {
  std::string name;  // "section.key", e.g. "initial.mass_factor"
  std::optional<double> fallback;
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
};
// Every real-valued key (all but the integer `run`), in file order: taken from the reader
// itself, so never out of date.
std::vector<SceneKey> SceneKeys();

// The scenes of TR-64 Table 4 in `dir`: every *.toml with a `run` number and [expect],
// ordered by run number. Throws InputError if there is none or one is bad.
std::vector<sim::SceneDef> LoadReportScenes(const std::filesystem::path& dir,
                                            const std::vector<std::string>& settings = {});
std::vector<sim::SceneDef> LoadReportScenesWith(const std::filesystem::path& dir,
                                                const std::vector<SceneSetting>& settings);

// The same, from text (for tests and for --set style overrides); `origin` names it in errors.
sim::SceneDef ParseScene(std::string_view toml_text, const std::filesystem::path& origin,
                         const std::vector<std::string>& settings = {});
sim::SceneDef ParseSceneWith(std::string_view toml_text, const std::filesystem::path& origin,
                             const std::vector<SceneSetting>& settings);

// "inertial" | "air"; throws InputError otherwise.
aero::TrimVelocity ParseTrimVelocity(std::string_view text);
const char* ToString(aero::TrimVelocity v);

// The names of the other choices, as scene files spell them.
const char* ToString(aero::TrimForceMass m);                // "reference" | "current"
const char* ToString(sim::SceneDef::Guidance::Schedule s);  // "table3" | "synthesized"
const char* ToString(sim::SceneDef::Sim::Stop s);           // "start-flare" | "touchdown"

// "off" | "dryden" | "von-karman", and "light" | "moderate" | "severe"; throw InputError
// otherwise.
sim::TurbulenceDef::Model ParseTurbulenceModel(std::string_view text);
const char* ToString(sim::TurbulenceDef::Model m);
sim::TurbulenceIntensity ParseTurbulenceIntensity(std::string_view text);
const char* ToString(sim::TurbulenceIntensity i);

// "rigid" | "point-mass" | "point-mass-lag"; throws InputError otherwise.
plant::PlantModel ParsePlantModel(std::string_view text);
const char* ToString(plant::PlantModel m);

}  // namespace vtol::io
