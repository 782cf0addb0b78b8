#include "io/vehicle_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/checked_file.h"
#include "base/excerpt.h"
#include "base/units.h"
#include "io/toml_table_reader.h"
#include "io/toml_text.h"
#include "sim/vehicle_keys.h"

namespace vtol::io {
namespace {

namespace fs = std::filesystem;

// A file of the table set, relative to its folder.
fs::path TableFile(TableReader& t, const fs::path& folder, const std::string& key, bool required) {
  if (!t.Has(key)) {
    if (required) t.FailKey(key, "is required: a file of the table set");
    t.String(key, "");
    return {};
  }
  const std::string name = t.String(key, "");
  if (name.empty()) t.FailKey(key, "must name a file");
  return folder / name;
}

sim::TableSetFiles ReadTableSet(TableReader& t, const fs::path& vehicle_file) {
  if (!t.Has("folder")) t.FailKey("folder", "is required: the table set's folder");
  const fs::path folder = (vehicle_file.parent_path() / t.String("folder", "")).lexically_normal();
  sim::TableSetFiles files;
  if (!t.Has("trim")) t.FailKey("trim", "is required: the trim tables, one per rate of descent");
  for (const std::string& name : t.Strings("trim")) files.trim.push_back(folder / name);
  if (files.trim.size() < 2) {
    t.FailKey("trim", "must list at least two trim tables (rates of descent to interpolate in)");
  }
  files.weights = TableFile(t, folder, "weights", true);
  files.stored_guidance = TableFile(t, folder, "stored_guidance", false);
  t.RejectUnknownKeys();
  return files;
}

// Every trim point of the tables must be flyable within the vehicle's control travel: a
// table the controls cannot reach is for another aircraft.
void CheckTrimWithinTravel(const sim::SimModel& m, const fs::path& file) {
  const tables::TrimTable& t = m.trim;
  for (const double vz : t.descent_rates_mps()) {
    for (const double vx : t.speeds_mps()) {
      const tables::TrimPoint p = t.Lookup(vx, vz).trim;
      const auto outside = [](double v, double lo, double hi) { return v < lo || v > hi; };
      const char* control =
          outside(p.dc_o_cm, m.vehicle.dc_min_cm, m.vehicle.dc_max_cm)   ? "collective"
          : outside(p.de_o_cm, m.vehicle.de_min_cm, m.vehicle.de_max_cm) ? "longitudinal stick"
                                                                         : nullptr;
      if (control) {
        throw InputError(
            file, 0,
            fmt::format("the trim tables' {} at {:.0f} kt and {:.0f} ft/min ({:.2f} cm "
                        "collective, {:.2f} cm stick) lies outside the vehicle's travel "
                        "([controls]): the tables are not this vehicle's",
                        control, vx / units::kMpsPerKnot, vz / units::kMpsPerFpm, p.dc_o_cm,
                        p.de_o_cm));
      }
    }
  }
}

}  // namespace

sim::SimModel LoadVehicle(const fs::path& vehicle_file) {
  return ParseVehicle(base::ReadWholeFile(vehicle_file, "vehicle file"), vehicle_file);
}

sim::SimModel ParseVehicle(std::string_view text, const fs::path& vehicle_file) {
  const toml::table root = ParseTomlText(text, vehicle_file);
  sim::SimModel m;
  TableReader top(root, vehicle_file, "");
  top.SetKeysDoc("docs/VEHICLES.md");
  m.vehicle_name = top.String("name", vehicle_file.stem().string());
  top.String("description", "");
  TableReader tables(top.Table("tables"), vehicle_file, "tables.");
  tables.SetKeysDoc("docs/VEHICLES.md");
  const sim::TableSetFiles files = ReadTableSet(tables, vehicle_file);

  const auto& keys = sim::VehicleNumbers();
  for (std::size_t i = 0; i < keys.size();) {
    const std::string group(keys[i].group);
    TableReader t(top.Table(group), vehicle_file, group + ".");
    t.SetKeysDoc("docs/VEHICLES.md");
    std::string missing;  // the first of the group's keys the file lacks
    for (; i < keys.size() && keys[i].group == group; ++i) {
      const std::string key(keys[i].key);
      const std::optional<double> v = t.OptionalNumber(key, keys[i].range);
      if (v) *keys[i].value(m) = *v;
      if (!v && missing.empty()) missing = key;
    }
    t.RejectUnknownKeys();  // a misspelt key is named as such, before the one it misses
    if (!missing.empty()) t.FailKey(missing, "is required (docs/VEHICLES.md)");
  }
  top.RejectUnknownKeys();
  if (const auto problem = sim::FindVehicleProblem(m)) {
    throw InputError(vehicle_file, 0,
                     fmt::format("'{}': {}", fmt::join(problem->keys, "', '"), problem->reason));
  }
  m.files.push_back(vehicle_file);
  sim::LoadTableSet(files, m);
  CheckTrimWithinTravel(m, vehicle_file);
  sim::FinishModel(m);
  return m;
}

bool IsVehiclePath(const std::string& vehicle) {
  return vehicle.find('/') != std::string::npos || fs::path(vehicle).extension() == ".toml";
}

fs::path VehiclePath(const fs::path& data_dir, const std::string& vehicle) {
  return IsVehiclePath(vehicle) ? fs::path(vehicle) : data_dir / "vehicles" / (vehicle + ".toml");
}

sim::SimModel LoadSceneModel(const fs::path& data_dir, const sim::SceneDef& scene) {
  return sim::WithVehicleSettings(LoadVehicle(VehiclePath(data_dir, scene.vehicle.file)),
                                  scene.vehicle);
}

sim::SimModel LoadDefaultModel(const fs::path& data_dir) {
  return LoadVehicle(VehiclePath(data_dir, kDefaultVehicle));
}

}  // namespace vtol::io
