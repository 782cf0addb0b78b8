#include "io/scene_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "guidance/nominal_trajectory.h"
#include "io/scene_schema.h"

namespace vtol::io {
namespace {

// The keys that --set settings gave, and the setting each came from: an error in one names
// the setting, not the file.
using SettingOrigins = std::map<std::string, std::string>;

int LineOf(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

// Reads the keys of one TOML table, remembering which it consumed so that anything left
// over can be rejected as unknown.
class TableReader {
 public:
  // With `keys`, every numeric key read is also described there (SceneKeys()).
  TableReader(const toml::table& table, const std::filesystem::path& file, std::string prefix,
              std::vector<SceneKey>* keys = nullptr, const SettingOrigins* origins = nullptr)
      : table_(table), file_(file), prefix_(std::move(prefix)), keys_(keys), origins_(origins) {}

  double Number(const std::string& key, double fallback, const Range& range) {
    Describe(key, fallback, range);
    const toml::node* n = Take(key);
    if (!n) return fallback;
    return NumberAt(*n, key, range, "must be a number", "must be finite", "must lie in ");
  }

  std::optional<double> OptionalNumber(const std::string& key,
                                       const Range& range = {-1e9, 1e9, false, false}) {
    if (!table_.contains(key)) {
      Describe(key, std::nullopt, range);
      used_.insert(key);
      return std::nullopt;
    }
    return Number(key, 0, range);
  }

  // The line of `key` if the table sets it, else 0.
  int LineOfKey(const std::string& key) const {
    const toml::node* n = table_.get(key);
    return n ? LineOf(*n) : 0;
  }

  int Integer(const std::string& key, int fallback, int lo, int hi) {
    const toml::node* n = Take(key);
    if (!n) return fallback;
    auto i = n->as_integer();
    if (!i) Fail(*n, key, "must be an integer");
    if (i->get() < lo || i->get() > hi) {
      Fail(*n, key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(i->get());
  }

  std::string String(const std::string& key, const std::string& fallback) {
    const toml::node* n = Take(key);
    if (!n) return fallback;
    auto s = n->as_string();
    if (!s) Fail(*n, key, "must be a string");
    return s->get();
  }

  // A string that must be one of `options`.
  std::string Choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<std::string> options) {
    const toml::node* n = table_.get(key);
    const std::string v = String(key, fallback);
    if (std::find(options.begin(), options.end(), v) == options.end()) {
      std::string list;
      for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
      Fail(*n, key, "must be one of " + list + ", not \"" + v + "\"");
    }
    return v;
  }

  bool Has(const std::string& key) const { return table_.contains(key); }

  // A list of numbers, `[1, 2.5]`, as rows of one; or a list of such lists, `[[1, 2], [3, 4]]`,
  // a row each; every number in `range`. Empty if absent.
  std::vector<std::vector<double>> NumberRows(const std::string& key, const Range& range) {
    const toml::node* n = Take(key);
    std::vector<std::vector<double>> rows;
    if (!n) return rows;
    const toml::array* a = n->as_array();
    if (!a) Fail(*n, key, "must be a list of numbers, [a, b, ...]");
    const auto number = [&](const toml::node& e) {
      return NumberAt(e, key, range, "must hold numbers only", "must hold finite numbers",
                      "must hold numbers in ");
    };
    if (!a->empty() && a->front().is_array()) {
      for (const toml::node& row : *a) {
        const toml::array* r = row.as_array();
        if (!r) Fail(row, key, "must be a list of numbers or a list of such lists, not both");
        rows.emplace_back();
        for (const toml::node& e : *r) rows.back().push_back(number(e));
      }
    } else {
      rows.emplace_back();
      for (const toml::node& e : *a) rows.back().push_back(number(e));
    }
    return rows;
  }

  // The tables of an array of tables, [[key]]; none if absent.
  std::vector<const toml::table*> Tables(const std::string& key) {
    const toml::node* n = Take(key);
    std::vector<const toml::table*> tables;
    if (!n) return tables;
    const toml::array* a = n->as_array();
    if (!a) Fail(*n, key, "must be an array of tables, [[" + key + "]]");
    for (const toml::node& e : *a) {
      if (!e.as_table()) Fail(e, key, "must be an array of tables, [[" + key + "]]");
      tables.push_back(e.as_table());
    }
    return tables;
  }

  // Fails at `key`'s line (or its setting), or without a line if the table lacks it.
  [[noreturn]] void FailKey(const std::string& key, const std::string& reason) const {
    const toml::node* n = table_.get(key);
    if (n) Fail(*n, key, reason);
    throw InputError(file_, 0, "'" + prefix_ + key + "' " + reason);
  }

  // A sub-table, or an empty one if absent.
  const toml::table& Table(const std::string& key) {
    const toml::node* n = Take(key);
    if (!n) return empty_;
    auto t = n->as_table();
    if (!t) Fail(*n, key, "must be a table, [" + key + "]");
    return *t;
  }

  void RejectUnknownKeys() const {
    for (auto&& [key, node] : table_) {
      const std::string k(key.str());
      if (!used_.count(k)) Fail(node, k, "unknown key (see docs/SCENES.md for the keys)");
    }
  }

  [[noreturn]] void Fail(const toml::node& n, const std::string& key,
                         const std::string& reason) const {
    const auto setting =
        origins_ ? origins_->find(prefix_ + key) : SettingOrigins::const_iterator();
    if (origins_ && setting != origins_->end()) {
      throw InputError(setting->second + ": '" + prefix_ + key + "' " + reason);
    }
    throw InputError(file_, LineOf(n), "'" + prefix_ + key + "' " + reason);
  }

 private:
  // The number at n, checked: the reasons name what is wrong.
  double NumberAt(const toml::node& n, const std::string& key, const Range& range,
                  const char* not_number, const char* not_finite, const char* outside) const {
    double v = 0;
    if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (auto f = n.as_floating_point()) {
      v = f->get();
    } else {
      Fail(n, key, not_number);
    }
    if (!std::isfinite(v)) Fail(n, key, not_finite);
    if (!range.Contains(v)) Fail(n, key, outside + range.Text());
    return v;
  }

  const toml::node* Take(const std::string& key) {
    used_.insert(key);
    return table_.get(key);
  }

  void Describe(const std::string& key, std::optional<double> fallback, const Range& r) {
    if (keys_) keys_->push_back({prefix_ + key, fallback, r.lo, r.hi, r.lo_open, r.hi_open});
  }

  const toml::table& table_;
  const std::filesystem::path& file_;
  std::string prefix_;
  std::vector<SceneKey>* keys_;
  const SettingOrigins* origins_;
  std::set<std::string> used_;
  toml::table empty_;
};

// Puts KEY=VALUE settings (the scene file's dotted keys: "initial.mass_factor=1.1",
// "aero.trim_velocity=air") into the parsed file, as if it had said so, so that the reader
// checks them as it checks the file's own keys. A VALUE that is not a TOML value is a
// string.
SettingOrigins ApplySettings(toml::table& root, const std::vector<std::string>& settings) {
  SettingOrigins origins;
  for (const std::string& setting : settings) {
    const std::string origin = "--set " + setting;
    const auto eq = setting.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(origin + ": expected KEY=VALUE, e.g. initial.mass_factor=1.1");
    }
    const std::string key = setting.substr(0, eq), text = setting.substr(eq + 1);
    toml::table value;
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
        throw InputError(origin + ": not a value: " + std::string(e.description()));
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
        throw InputError(origin + fmt::format(": the scene has {} gusts: '{}' may name gust 1 "
                                              "to {}",
                                              gusts ? gusts->size() : 0, key,
                                              gusts ? gusts->size() + 1 : 1));
      }
      if (n == gusts->size() + 1) gusts->push_back(toml::table{});
      table = (*gusts)[n - 1].as_table();
      leaf = key.substr(dot + 1);
      if (!table) throw InputError(origin + ": [[gust]] must be an array of tables");
    } else if (const auto dot = key.find('.'); dot != std::string::npos) {
      const std::string section = key.substr(0, dot);
      leaf = key.substr(dot + 1);
      if (!root.contains(section)) root.insert(section, toml::table{});
      table = root.get(section)->as_table();
      if (!table || leaf.empty() || leaf.find('.') != std::string::npos) {
        throw InputError(origin + ": '" + key + "' is not a scene key (see vtolsim scene-keys)");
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

sim::SceneDef ReadScene(const toml::table& root, const std::filesystem::path& file,
                        std::vector<SceneKey>* keys = nullptr,
                        const SettingOrigins* origins = nullptr) {
  sim::SceneDef d;  // the defaults (sim/scene.h)
  TableReader top(root, file, "", keys, origins);
  d.name = top.String("name", file.stem().string());
  d.description = top.String("description", d.description);
  d.report_run = top.Integer("run", d.report_run, 0, 999);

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
  throw InputError("trim velocity must be \"inertial\" or \"air\", not \"" + std::string(text) +
                   "\"");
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
  throw InputError("model must be \"rigid\", \"point-mass\" or \"point-mass-lag\", not \"" +
                   std::string(text) + "\"");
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
  throw InputError("turbulence model must be \"off\", \"dryden\" or \"von-karman\", not \"" +
                   std::string(text) + "\"");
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
  throw InputError("turbulence intensity must be \"light\", \"moderate\" or \"severe\", not \"" +
                   std::string(text) + "\"");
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

sim::SceneDef ParseScene(std::string_view toml_text, const std::filesystem::path& origin,
                         const std::vector<std::string>& settings) {
  toml::table root;
  try {
    root = toml::parse(toml_text, origin.string());
  } catch (const toml::parse_error& e) {
    throw InputError(origin, static_cast<int>(e.source().begin.line),
                     "malformed TOML: " + std::string(e.description()));
  }
  const SettingOrigins origins = ApplySettings(root, settings);
  return ReadScene(root, origin, nullptr, &origins);
}

sim::SceneDef LoadScene(const std::filesystem::path& path,
                        const std::vector<std::string>& settings) {
  return ParseScene(base::ReadWholeFile(path, "scene file"), path, settings);
}

}  // namespace vtol::io

namespace vtol::io {

std::vector<sim::SceneDef> LoadReportScenes(const std::filesystem::path& dir,
                                            const std::vector<std::string>& settings) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, 0, "not a scenes directory");
  std::vector<sim::SceneDef> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    sim::SceneDef scene = LoadScene(entry.path(), settings);
    if (scene.report_run > 0 && scene.expect) scenes.push_back(std::move(scene));
  }
  if (scenes.empty()) throw InputError(dir, 0, "no scene with a 'run' number and [expect]");
  std::sort(scenes.begin(), scenes.end(),
            [](const auto& a, const auto& b) { return a.report_run < b.report_run; });
  return scenes;
}

}  // namespace vtol::io
