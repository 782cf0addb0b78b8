// The constant model of a simulation: everything loaded once from tables/ and shared,
// read-only, by every run (MuJoCo's mjModel). The evolving state is sim::SimState.
#pragma once

#include <filesystem>
#include <vector>

#include "aero/near_trim.h"
#include "fcs/control_law.h"
#include "fcs/gains.h"
#include "guidance/schedule.h"
#include "guidance/synthesis.h"
#include "sim/landing.h"
#include "tables/gear.h"
#include "tables/trim_table.h"
#include "tables/vehicle.h"

namespace vtol::sim {

struct SimModel {
  tables::VehicleData vehicle;          // Table B-I
  tables::TrimTable trim;               // Tables B-II..B-IV
  fcs::FcsGains gains;                  // Figure 4
  guidance::GuidanceSchedule schedule;  // Table 3 (or another schedule)
  guidance::SynthesisWeights weights;   // Table 2
  tables::GearData gear;                // our landing-gear estimate, for touchdown
  LandingCriteria landing;              // what a touchdown is judged by
  aero::NearTrimConstants aero_constants;
  fcs::ControlLimits limits;
  std::vector<std::filesystem::path> files;  // every table file read, for provenance
};

// Loads tables/ under data_dir; throws InputError naming the first defective file.
SimModel LoadModel(const std::filesystem::path& data_dir);

}  // namespace vtol::sim
