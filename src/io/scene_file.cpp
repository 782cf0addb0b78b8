#include "io/scene_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "base/checked_file.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "guidance/nominal_trajectory.h"
#include "io/scene_schema.h"
#include "io/toml_table_reader.h"
#include "io/toml_text.h"
#include "io/vehicle_file.h"

namespace vtol::io {
namespace {

// Puts KEY=VALUE settings (the scene file's dotted keys: "initial.mass_factor=1.1",
// "aero.trim_velocity=air") into the parsed file, as if it had said so, so that the reader
// checks them as it checks the file's own keys. A VALUE that is not a TOML value is a
// string.
SettingOrigins ApplySettings(toml::table& root, const std::vector<SceneSetting>& settings) {
  SettingOrigins origins;
  for (const auto& [setting, origin] : settings) {
    const auto eq = setting.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(origin + ": expected KEY=VALUE, e.g. initial.mass_factor=1.1");
    }
    if (setting.find_first_of("\r\n") != std::string::npos) {
      throw InputError(origin + ": a setting is one line: KEY=VALUE without a line break");
    }
    const std::string key = setting.substr(0, eq), text = setting.substr(eq + 1);
    toml::table value;
    CheckTomlShape(text, origin);
    try {
      value = toml::parse("v = " + text, origin);
    } catch (const toml::parse_error&) {
      // A bare word (aero.trim_velocity=air): the string itself, quoted for TOML.
      std::string quoted = "\"";
      for (const char c : text) {
        if (c == '"' || c == '\\') quoted += '\\';
        quoted += c;
      }
      try {
        value = toml::parse("v = " + quoted + "\"", origin);
      } catch (const toml::parse_error& e) {
        throw InputError(
            fmt::format("{}: not a value: {}", origin, base::Excerpt(e.description(), 200)));
      }
    }
    toml::table* table = &root;
    std::string leaf = key;
    if (const std::size_t n = GustNumberOf(key)) {
      // A gust's key, gust.N.key: gust N of the file's [[gust]] list, or one more.
      const auto dot = key.find('.', 5);
      if (!root.contains("gust")) root.insert("gust", toml::array{});
      toml::array* gusts = root.get("gust")->as_array();
      if (!gusts || n > gusts->size() + 1) {
        throw InputError(origin + fmt::format(": the scene has {} gusts: {} may name gust 1 "
                                              "to {}",
                                              gusts ? gusts->size() : 0, base::QuotedExcerpt(key),
                                              gusts ? gusts->size() + 1 : 1));
      }
      if (n == gusts->size() + 1) gusts->push_back(toml::table{});
      table = (*gusts)[n - 1].as_table();
      leaf = key.substr(dot + 1);
      if (!table) throw InputError(origin + ": [[gust]] must be an array of tables");
    } else if (key.find('.') != std::string::npos) {
      // section.key, or vehicle.group.key: each table on the way made if the file lacks it.
      const bool vehicle = key.rfind("vehicle.", 0) == 0;
      std::size_t from = 0;
      for (int depth = 0;; ++depth) {
        const auto dot = key.find('.', from);
        if (dot == std::string::npos) break;
        const std::string part = key.substr(from, dot - from);
        if (part.empty() || depth == (vehicle ? 2 : 1) || !table) table = nullptr;
        if (!table) break;
        if (!table->contains(part)) table->insert(part, toml::table{});
        table = table->get(part)->as_table();
        from = dot + 1;
      }
      leaf = key.substr(from);
      if (!table || leaf.empty()) {
        throw InputError(fmt::format("{}: {} is not a scene key (see vtolsim scene-keys)", origin,
                                     base::QuotedExcerpt(key)));
      }
    }
    table->insert_or_assign(leaf, *value.get("v"));
    origins[key] = origin;
  }
  return origins;
}

// The numeric keys of `section` (scene_schema.h), read into `d`; a key the file does not
// set keeps SceneDef's default.
void ReadNumbers(TableReader& table, std::string_view section, sim::SceneDef& d) {
  for (const SceneNumber& k : SceneNumbers()) {
    if (k.section != section) continue;
    if (k.value) {
      double& v = *k.value(d);
      v = table.Number(std::string(k.key), v, k.range);
      if (k.whole && v != std::floor(v))
        table.FailKey(std::string(k.key), "must be a whole number");
    } else {
      *k.optional(d) = table.OptionalNumber(std::string(k.key), k.range);
    }
  }
}

// [wind]'s profile_h_m, profile_x_m, profile_wx_mps and profile_wz_mps (sim/wind.h).
void ReadProfile(TableReader& wind, sim::WindProfile& p) {
  // The ranges of wx_mps and wz_mps for the winds; the approach's for the breakpoints.
  const auto h = wind.NumberRows("profile_h_m", {-1e3, 1e5});
  const auto x = wind.NumberRows("profile_x_m", {-1e5, 1e5});
  const auto wx = wind.NumberRows("profile_wx_mps", {-40, 40});
  const auto wz = wind.NumberRows("profile_wz_mps", {-20, 20});
  if (h.empty() && x.empty() && wx.empty() && wz.empty()) return;
  if (h.empty()) {
    wind.FailKey(!wx.empty()   ? "profile_wx_mps"
                 : !wz.empty() ? "profile_wz_mps"
                               : "profile_x_m",
                 "needs profile_h_m, the altitudes the profile is given at");
  }
  const auto breaks = [&](const std::vector<std::vector<double>>& rows, const std::string& key) {
    if (rows.size() != 1 || rows[0].empty()) wind.FailKey(key, "must be one list of numbers");
    for (std::size_t i = 1; i < rows[0].size(); ++i) {
      if (!(rows[0][i] > rows[0][i - 1])) wind.FailKey(key, "must increase strictly");
    }
    return rows[0];
  };
  p.h_m = breaks(h, "profile_h_m");
  if (!x.empty()) p.x_m = breaks(x, "profile_x_m");
  const std::size_t ranges = p.x_m.empty() ? 1 : p.x_m.size();
  const auto grid = [&](const std::vector<std::vector<double>>& rows, const std::string& key) {
    std::vector<double> values;
    if (rows.empty()) return std::vector<double>(ranges * p.h_m.size(), 0.0);
    const bool shaped = rows.size() == ranges;
    for (const auto& row : rows) {
      if (!shaped || row.size() != p.h_m.size()) {
        wind.FailKey(key, p.x_m.empty()
                              ? fmt::format("must have one value per altitude of profile_h_m ({})",
                                            p.h_m.size())
                              : fmt::format("must have one list per range of profile_x_m ({}), "
                                            "each of one value per altitude ({})",
                                            ranges, p.h_m.size()));
      }
      values.insert(values.end(), row.begin(), row.end());
    }
    return values;
  };
  p.wx_mps = grid(wx, "profile_wx_mps");
  p.wz_mps = grid(wz, "profile_wz_mps");
}

// One [[gust]]: axis, start_x_m with length_m or start_t_s with duration_s, amplitude_mps.
sim::DiscreteGust ReadGust(TableReader& t) {
  const auto number = [&](std::string_view key) {
    const auto& keys = GustNumbers();
    const auto g =
        std::find_if(keys.begin(), keys.end(), [&](const GustNumber& k) { return k.key == key; });
    return t.OptionalNumber(std::string(key), g->range);
  };
  sim::DiscreteGust g;
  g.axis = t.Choice("axis", "x", {"x", "z"}) == "z" ? sim::DiscreteGust::Axis::kZ
                                                    : sim::DiscreteGust::Axis::kX;
  const auto start_x = number("start_x_m"), start_t = number("start_t_s");
  const auto length = number("length_m"), duration = number("duration_s");
  const auto amplitude = number("amplitude_mps");
  t.RejectUnknownKeys();
  if (start_x.has_value() == start_t.has_value()) {
    t.FailKey(start_x ? "start_x_m" : "start_t_s",
              "a gust starts at a range (start_x_m, with length_m) or at a time (start_t_s, "
              "with duration_s): give one");
  }
  if (start_x && (!length || duration)) {
    t.FailKey("start_x_m", "a gust that starts at a range needs length_m (not duration_s)");
  }
  if (start_t && (!duration || length)) {
    t.FailKey("start_t_s", "a gust that starts at a time needs duration_s (not length_m)");
  }
  if (!amplitude) t.FailKey("amplitude_mps", "is required: the gust's peak, m/s");
  g.start = start_x ? sim::DiscreteGust::Start::kRange : sim::DiscreteGust::Start::kTime;
  g.start_at = start_x ? *start_x : *start_t;
  g.length = start_x ? *length : *duration;
  g.amplitude_mps = *amplitude;
  return g;
}

// [vehicle]: the file it names (a name in vehicles/, or a path: from the scene's folder, or
// from the working directory for --set vehicle.file), and [vehicle.GROUP] numbers over it.
void ReadVehicle(TableReader& top, const std::filesystem::path& file, std::vector<SceneKey>* keys,
                 const SettingOrigins* origins, sim::SceneDef& d) {
  sim::VehicleSettings& v = d.vehicle;
  TableReader vehicle(top.Table("vehicle"), file, "vehicle.", keys, origins);
  if (vehicle.Has("file")) {
    v.file = vehicle.String("file", v.file);
    if (v.file.empty()) vehicle.FailKey("file", "must name a vehicle, e.g. \"yhc-1a\"");
    const bool set = origins && origins->count("vehicle.file");
    if (IsVehiclePath(v.file)) {
      v.file =
          std::filesystem::absolute((set ? std::filesystem::path() : file.parent_path()) / v.file)
              .lexically_normal()
              .string();
    }
  }
  const auto& numbers = sim::VehicleNumbers();
  for (const sim::VehicleNumber& k : numbers) {
    if (&k != &numbers.front() && (&k - 1)->group == k.group) continue;  // a reader a group
    const std::string section = "vehicle." + std::string(k.group);
    TableReader t(vehicle.Table(std::string(k.group)), file, section + ".", keys, origins);
    ReadNumbers(t, section, d);
    t.RejectUnknownKeys();
    for (std::size_t i = 0; i < numbers.size(); ++i) {
      if (numbers[i].group != k.group || !v.set[i]) continue;
      const std::string name = section + "." + std::string(numbers[i].key);
      const auto setting = origins ? origins->find(name) : SettingOrigins::const_iterator();
      v.where[i] =
          origins && setting != origins->end()
              ? setting->second
              : fmt::format("{}:{}", file.string(), t.LineOfKey(std::string(numbers[i].key)));
    }
  }
  vehicle.RejectUnknownKeys();
}

sim::SceneDef ReadScene(const toml::table& root, const std::filesystem::path& file,
                        std::vector<SceneKey>* keys = nullptr,
                        const SettingOrigins* origins = nullptr) {
  sim::SceneDef d;  // the defaults (sim/scene.h)
  TableReader top(root, file, "", keys, origins);
  d.name = top.String("name", file.stem().string());
  d.description = top.String("description", d.description);
  d.report_run = top.Integer("run", d.report_run, 0, 999);

  ReadVehicle(top, file, keys, origins, d);

  TableReader initial(top.Table("initial"), file, "initial.", keys, origins);
  ReadNumbers(initial, "initial", d);
  initial.RejectUnknownKeys();

  TableReader wind(top.Table("wind"), file, "wind.", keys, origins);
  ReadNumbers(wind, "wind", d);
  ReadProfile(wind, d.wind.profile);
  wind.RejectUnknownKeys();

  std::size_t gust_number = 0;
  for (const toml::table* g : top.Tables("gust")) {
    TableReader gust(*g, file, fmt::format("gust.{}.", ++gust_number), nullptr, origins);
    d.gusts.push_back(ReadGust(gust));
  }

  TableReader turb(top.Table("turbulence"), file, "turbulence.", keys, origins);
  d.turbulence.model = ParseTurbulenceModel(
      turb.Choice("model", ToString(d.turbulence.model), {"off", "dryden", "von-karman"}));
  if (turb.Has("intensity")) {
    d.turbulence.intensity =
        ParseTurbulenceIntensity(turb.Choice("intensity", "", {"light", "moderate", "severe"}));
  }
  ReadNumbers(turb, "turbulence", d);
  turb.RejectUnknownKeys();

  TableReader nav(top.Table("navigation"), file, "navigation.", keys, origins);
  ReadNumbers(nav, "navigation", d);
  nav.RejectUnknownKeys();

  TableReader aero(top.Table("aero"), file, "aero.", keys, origins);
  d.aero.trim_velocity = ParseTrimVelocity(
      aero.Choice("trim_velocity", ToString(d.aero.trim_velocity), {"inertial", "air"}));
  d.aero.trim_force_mass = aero.Choice("trim_force_mass", ToString(d.aero.trim_force_mass),
                                       {"reference", "current"}) == "current"
                               ? aero::TrimForceMass::kCurrent
                               : aero::TrimForceMass::kReference;
  aero.RejectUnknownKeys();

  TableReader guid(top.Table("guidance"), file, "guidance.", keys, origins);
  d.guidance.schedule =
      guid.Choice("schedule", ToString(d.guidance.schedule), {"table3", "synthesized"}) == "table3"
          ? sim::SceneDef::Guidance::Schedule::kTable3
          : sim::SceneDef::Guidance::Schedule::kSynthesized;
  ReadNumbers(guid, "guidance", d);
  guid.RejectUnknownKeys();

  TableReader nom(top.Table("nominal"), file, "nominal.", keys, origins);
  ReadNumbers(nom, "nominal", d);
  nom.RejectUnknownKeys();
  if (d.glide_path_deg) {
    if (nom.Has("glide_vz_mps")) {
      nom.FailKey("glide_path_deg", "and 'nominal.glide_vz_mps' both give the glide: give one");
    }
    d.nominal.glide_vz_mps = d.nominal.cruise_vx_mps * std::tan(*d.glide_path_deg * M_PI / 180);
    for (const SceneNumber& k : SceneNumbers()) {
      if (k.Name() != "nominal.glide_vz_mps" || k.range.Contains(d.nominal.glide_vz_mps)) continue;
      nom.FailKey("glide_path_deg",
                  fmt::format("gives a descent of {:.3g} m/s at cruise_vx_mps = {} m/s, and "
                              "glide_vz_mps must lie in {}",
                              d.nominal.glide_vz_mps, d.nominal.cruise_vx_mps, k.range.Text()));
    }
  }
  // A nominal of its own flies the guidance synthesized along it (Riccati eq. 14), unless
  // the file asks for a schedule; Table 3 belongs to the report's approach alone.
  const bool report_approach = guidance::IsReportApproach(d.nominal);
  if (!guid.Has("schedule") && !report_approach) {
    d.guidance.schedule = sim::SceneDef::Guidance::Schedule::kSynthesized;
  }

  TableReader simt(top.Table("sim"), file, "sim.", keys, origins);
  d.sim.stop =
      simt.Choice("stop", ToString(d.sim.stop), {"start-flare", "touchdown"}) == "touchdown"
          ? sim::SceneDef::Sim::Stop::kTouchdown
          : sim::SceneDef::Sim::Stop::kStartFlare;
  d.sim.model = ParsePlantModel(
      simt.Choice("model", ToString(d.sim.model), {"rigid", "point-mass", "point-mass-lag"}));
  ReadNumbers(simt, "sim", d);
  simt.RejectUnknownKeys();
  // The terminal errors are taken where the flare starts: the nominal's own start-flare.
  if (!simt.Has("stop_x_m") && !report_approach) {
    try {
      d.sim.stop_x_m = guidance::NominalTrajectory(d.nominal).FlareStartX();
    } catch (const InputError&) {
      // No path: FindConsistencyProblem says so, naming the keys.
    }
  }

  // Each value is in its range; together they may still not be flyable. Name the keys at
  // fault that this file (or a --set) set, at the first one's line (or setting).
  if (const auto problem = FindConsistencyProblem(d)) {
    const std::map<std::string, const TableReader*> readers = {
        {"initial", &initial}, {"wind", &wind},   {"turbulence", &turb}, {"navigation", &nav},
        {"guidance", &guid},   {"nominal", &nom}, {"sim", &simt}};
    std::string set, setting;
    int line = 0;
    for (const std::string& key : problem->keys) {
      const auto dot = key.find('.');
      const auto from_setting = origins ? origins->find(key) : SettingOrigins::const_iterator();
      const bool by_setting = origins && from_setting != origins->end();
      const int l = by_setting ? 0 : readers.at(key.substr(0, dot))->LineOfKey(key.substr(dot + 1));
      if (!by_setting && !l) continue;
      set += (set.empty() ? "" : ", ") + key;
      if (by_setting && setting.empty()) setting = from_setting->second;
      line = line ? line : l;
    }
    if (set.empty()) {
      for (const std::string& key : problem->keys) set += (set.empty() ? "" : ", ") + key;
    }
    if (!setting.empty()) {
      throw InputError(setting + ": '" + set + "': " + problem->reason);
    }
    throw InputError(file, line, fmt::format("'{}': {}", set, problem->reason));
  }

  TableReader expect(top.Table("expect"), file, "expect.", keys, origins);
  const auto dh = expect.OptionalNumber("dh_m");
  const auto dvx = expect.OptionalNumber("dvx_mps");
  const auto dvz = expect.OptionalNumber("dvz_mps");
  expect.RejectUnknownKeys();
  if (dh || dvx || dvz) {
    if (!(dh && dvx && dvz)) {
      throw InputError(file, 0, "[expect] needs all of dh_m, dvx_mps, dvz_mps, or none");
    }
    d.expect = sim::TerminalErrors{*dh, *dvx, *dvz};
  }
  top.RejectUnknownKeys();
  return d;
}

}  // namespace

std::vector<SceneKey> SceneKeys() {
  std::vector<SceneKey> keys;
  ReadScene(toml::table{}, "", &keys);
  for (const GustNumber& g : GustNumbers()) {
    keys.push_back({"gust.N." + std::string(g.key), std::nullopt, g.range.lo, g.range.hi,
                    g.range.lo_open, g.range.hi_open});
  }
  return keys;
}

aero::TrimVelocity ParseTrimVelocity(std::string_view text) {
  if (text == "inertial") return aero::TrimVelocity::kInertial;
  if (text == "air") return aero::TrimVelocity::kAir;
  throw InputError(fmt::format("trim velocity must be \"inertial\" or \"air\", not \"{}\"",
                               base::Excerpt(text)));
}

const char* ToString(aero::TrimVelocity v) {
  return v == aero::TrimVelocity::kAir ? "air" : "inertial";
}

const char* ToString(aero::TrimForceMass m) {
  return m == aero::TrimForceMass::kCurrent ? "current" : "reference";
}

const char* ToString(sim::SceneDef::Guidance::Schedule s) {
  return s == sim::SceneDef::Guidance::Schedule::kSynthesized ? "synthesized" : "table3";
}

const char* ToString(sim::SceneDef::Sim::Stop s) {
  return s == sim::SceneDef::Sim::Stop::kTouchdown ? "touchdown" : "start-flare";
}

plant::PlantModel ParsePlantModel(std::string_view text) {
  if (text == "rigid") return plant::PlantModel::kRigid;
  if (text == "point-mass") return plant::PlantModel::kPointMass;
  if (text == "point-mass-lag") return plant::PlantModel::kPointMassLag;
  throw InputError(
      fmt::format("model must be \"rigid\", \"point-mass\" or \"point-mass-lag\", not \"{}\"",
                  base::Excerpt(text)));
}

const char* ToString(plant::PlantModel m) {
  switch (m) {
    case plant::PlantModel::kRigid:
      return "rigid";
    case plant::PlantModel::kPointMass:
      return "point-mass";
    case plant::PlantModel::kPointMassLag:
      return "point-mass-lag";
  }
  return "?";
}

sim::TurbulenceDef::Model ParseTurbulenceModel(std::string_view text) {
  if (text == "off") return sim::TurbulenceDef::Model::kOff;
  if (text == "dryden") return sim::TurbulenceDef::Model::kDryden;
  if (text == "von-karman") return sim::TurbulenceDef::Model::kVonKarman;
  throw InputError(
      fmt::format("turbulence model must be \"off\", \"dryden\" or \"von-karman\", not \"{}\"",
                  base::Excerpt(text)));
}

const char* ToString(sim::TurbulenceDef::Model m) {
  switch (m) {
    case sim::TurbulenceDef::Model::kOff:
      return "off";
    case sim::TurbulenceDef::Model::kDryden:
      return "dryden";
    case sim::TurbulenceDef::Model::kVonKarman:
      return "von-karman";
  }
  return "?";
}

sim::TurbulenceIntensity ParseTurbulenceIntensity(std::string_view text) {
  if (text == "light") return sim::TurbulenceIntensity::kLight;
  if (text == "moderate") return sim::TurbulenceIntensity::kModerate;
  if (text == "severe") return sim::TurbulenceIntensity::kSevere;
  throw InputError(
      fmt::format("turbulence intensity must be \"light\", \"moderate\" or \"severe\", not \"{}\"",
                  base::Excerpt(text)));
}

const char* ToString(sim::TurbulenceIntensity i) {
  switch (i) {
    case sim::TurbulenceIntensity::kLight:
      return "light";
    case sim::TurbulenceIntensity::kModerate:
      return "moderate";
    case sim::TurbulenceIntensity::kSevere:
      return "severe";
  }
  return "?";
}

sim::SceneDef ParseSceneWith(std::string_view toml_text, const std::filesystem::path& origin,
                             const std::vector<SceneSetting>& settings) {
  toml::table root = ParseTomlText(toml_text, origin);
  const SettingOrigins origins = ApplySettings(root, settings);
  return ReadScene(root, origin, nullptr, &origins);
}

sim::SceneDef ParseScene(std::string_view toml_text, const std::filesystem::path& origin,
                         const std::vector<std::string>& settings) {
  return ParseSceneWith(toml_text, origin, SetOptions(settings));
}

sim::SceneDef LoadSceneWith(const std::filesystem::path& path,
                            const std::vector<SceneSetting>& settings) {
  return ParseSceneWith(base::ReadWholeFile(path, "scene file"), path, settings);
}

sim::SceneDef LoadScene(const std::filesystem::path& path,
                        const std::vector<std::string>& settings) {
  return LoadSceneWith(path, SetOptions(settings));
}

std::vector<SceneSetting> SetOptions(const std::vector<std::string>& settings) {
  std::vector<SceneSetting> out;
  for (const std::string& s : settings)
    out.push_back({s, fmt::format("--set {}", base::Excerpt(s))});
  return out;
}

}  // namespace vtol::io

namespace vtol::io {

std::vector<sim::SceneDef> LoadReportScenes(const std::filesystem::path& dir,
                                            const std::vector<std::string>& settings) {
  return LoadReportScenesWith(dir, SetOptions(settings));
}

std::vector<sim::SceneDef> LoadReportScenesWith(const std::filesystem::path& dir,
                                                const std::vector<SceneSetting>& settings) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, 0, "not a scenes directory");
  std::vector<sim::SceneDef> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    sim::SceneDef scene = LoadSceneWith(entry.path(), settings);
    if (scene.report_run > 0 && scene.expect) scenes.push_back(std::move(scene));
  }
  if (scenes.empty()) throw InputError(dir, 0, "no scene with a 'run' number and [expect]");
  std::sort(scenes.begin(), scenes.end(),
            [](const auto& a, const auto& b) { return a.report_run < b.report_run; });
  return scenes;
}

}  // namespace vtol::io
