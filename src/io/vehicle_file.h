// Reads a vehicle file (vehicles/*.toml; docs/VEHICLES.md lists its keys) and the table set
// it names into the constant model a run flies.
//   name, description
//   [tables]   folder, trim = [three files], weights, stored_guidance (optional)
//   [mass] [controls] [fcs] [commands] [gear] [touchdown] [fuel]: sim/vehicle_keys.h
// Every number is required; a missing, unknown, non-finite or out-of-range key, a vehicle
// that cannot trim within its control travel, or a defective table throws InputError
// naming the file, the line and the key.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::io {

inline constexpr const char* kDefaultVehicle = "yhc-1a";

sim::SimModel LoadVehicle(const std::filesystem::path& vehicle_file);
// The same, of a vehicle file's text (read from `vehicle_file`, which names it in errors and
// is where its table folder is taken from).
sim::SimModel ParseVehicle(std::string_view text, const std::filesystem::path& vehicle_file);

// Whether a scene's vehicle is a path (it holds a '/' or ends in .toml) rather than a name.
bool IsVehiclePath(const std::string& vehicle);

// The file a scene's vehicle names: a bare name is data_dir/vehicles/NAME.toml; a path (the
// scene reader makes one relative to the scene's folder) is taken as it is.
std::filesystem::path VehiclePath(const std::filesystem::path& data_dir,
                                  const std::string& vehicle);

// The model `scene` flies: its vehicle from data_dir with its [vehicle] settings over it.
sim::SimModel LoadSceneModel(const std::filesystem::path& data_dir, const sim::SceneDef& scene);

// The default vehicle, for commands without a scene (table4, trim, gains).
sim::SimModel LoadDefaultModel(const std::filesystem::path& data_dir);

}  // namespace vtol::io
