// The YHC-1A's physical characteristics and control travel limits (Table B-I).
#pragma once

#include <filesystem>

namespace vtol::tables {

struct VehicleData {
  double mass_kg = 0;    // operating mass (13,400 lb)
  double iyy_kgm2 = 0;   // pitching moment of inertia
  double area_m2 = 0;    // reference area S
  double chord_m = 0;    // reference chord c
  double dc_min_cm = 0;  // collective stick travel
  double dc_max_cm = 0;
  double de_min_cm = 0;  // longitudinal stick travel
  double de_max_cm = 0;
};

// Throws InputError on a missing or malformed file or a physically impossible value.
VehicleData LoadVehicle(const std::filesystem::path& path);

}  // namespace vtol::tables
