// The numbers of a vehicle file (vehicles/*.toml), once: each key's place in sim::SimModel
// (in the file's unit) and the interval it must lie in. The vehicle reader (io/vehicle_file.cpp), a
// scene's [vehicle] settings, `vtolsim scene-keys` and docs/VEHICLES.md follow this list.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/range.h"
#include "sim/model.h"

namespace vtol::sim {

inline constexpr std::size_t kVehicleNumberCount = 34;

struct VehicleNumber {
  std::string_view group;  // the file's table: "mass", "controls", "fcs", ...
  std::string_view key;    // "k_vz"
  base::Range range;       // in the file's unit
  double* (*value)(SimModel&) = nullptr;
  double to_model = 1;  // the file's unit in the model's (degrees to radians)

  std::string Name() const;             // "fcs.k_vz"
  double Get(const SimModel& m) const;  // in the file's unit
  void Set(SimModel& m, double file_value) const;
};

const std::array<VehicleNumber, kVehicleNumberCount>& VehicleNumbers();

// A scene's vehicle: the file it names and the numbers it sets over that file's
// ([vehicle.fcs] k_vz = ..., --set vehicle.fcs.k_vz=...), by VehicleNumbers() index.
struct VehicleSettings {
  std::string file = "yhc-1a";  // a name in the data's vehicles/, or a path to a .toml
  std::array<std::optional<double>, kVehicleNumberCount> set{};
  // Where each was set, for a message: "scene.toml:12" or "--set vehicle.fcs.k_vz=-3".
  std::array<std::string, kVehicleNumberCount> where{};
  bool Any() const;
  // Sets the number of `name` ("fcs.k_vz"); throws InputError for a name not in the list.
  void Set(std::string_view name, double value);
  std::optional<double> Get(std::string_view name) const;
};

// What makes a vehicle unflyable beyond one key's range (a control's min above its max, a
// gain product eqs. (33)-(35) divide by that is zero): the keys at fault and why.
struct VehicleProblem {
  std::vector<std::string> keys;  // "controls.collective_min_cm", ...
  std::string reason;
};
std::optional<VehicleProblem> FindVehicleProblem(const SimModel& m);

// The model with a scene's settings over its vehicle's numbers, derived members updated.
// Throws InputError naming the keys ("vehicle.controls...") and where the first was set if
// they make it unflyable.
SimModel WithVehicleSettings(const SimModel& m, const VehicleSettings& s);

}  // namespace vtol::sim
