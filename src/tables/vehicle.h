// A vehicle's masses and control travel (for the YHC-1A, TR-64 Table B-I; vehicles/*.toml).
#pragma once

namespace vtol::tables {

struct VehicleData {
  double reference_mass_kg = 0;  // the mass its trim tables were computed at (13,400 lb)
  double mass_kg = 0;            // operating mass: the start's, before initial.mass_factor
  double iyy_kgm2 = 0;           // pitching moment of inertia
  double dc_min_cm = 0;          // collective stick travel
  double dc_max_cm = 0;
  double de_min_cm = 0;  // longitudinal stick travel
  double de_max_cm = 0;
};

}  // namespace vtol::tables
