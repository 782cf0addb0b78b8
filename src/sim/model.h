// The constant model of a simulation: a vehicle (vehicles/*.toml) and the table set it
// names, loaded once and shared, read-only, by every run (MuJoCo's mjModel). The evolving
// state is sim::SimState.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "aero/near_trim.h"
#include "fcs/control_law.h"
#include "fcs/gains.h"
#include "guidance/schedule.h"
#include "guidance/synthesis.h"
#include "sim/landing.h"
#include "tables/gear.h"
#include "tables/landing_limits.h"
#include "tables/trim_table.h"
#include "tables/vehicle.h"

namespace vtol::sim {

struct SimModel {
  // The vehicle file's numbers (sim/vehicle_keys.h lists them).
  std::string vehicle_name;
  tables::VehicleData vehicle;             // masses, inertia, control travel (Table B-I)
  fcs::FcsGains gains;                     // Figure 4
  guidance::CommandLimits command_limits;  // the guidance commands' bounds
  tables::GearData gear;                   // our landing-gear estimate, for touchdown
  tables::LandingLimits landing_limits;    // what a touchdown is judged by
  double fuel_flow_factor = 1;             // times the tables' fuel flow (eq. 26)
  // Its table set.
  tables::TrimTable trim;               // Tables B-II..B-IV
  guidance::SynthesisWeights weights;   // Table 2
  bool has_stored_guidance = false;     // the set has a Table 3
  guidance::GuidanceSchedule schedule;  // Table 3 (when has_stored_guidance)
  // Derived from the numbers above (FinishModel).
  LandingCriteria landing;
  aero::NearTrimConstants aero_constants;
  fcs::ControlLimits limits;
  std::vector<std::filesystem::path> files;  // the vehicle file and every table read
};

// The files of a table set, as a vehicle file names them.
struct TableSetFiles {
  std::vector<std::filesystem::path> trim;  // Tables B-II..B-IV: one per rate of descent
  std::filesystem::path weights;            // Table 2
  std::filesystem::path stored_guidance;    // Table 3; empty if the set has none
};

// Loads the tables into `m` (throws InputError naming the first defective file).
void LoadTableSet(const TableSetFiles& files, SimModel& m);

// Computes the derived members from the vehicle's numbers; call after changing any.
void FinishModel(SimModel& m);

}  // namespace vtol::sim
