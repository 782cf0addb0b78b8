#include "sim/model.h"

#include "base/units.h"

namespace vtol::sim {

SimModel LoadModel(const std::filesystem::path& data_dir) {
  const auto t = data_dir / "tables";
  const std::filesystem::path vehicle = t / "table_b1_vehicle.csv",
                              trim_0 = t / "table_b2_rod_0fpm.csv",
                              trim_descending = t / "table_b3_rod_1500fpm.csv",
                              trim_climbing = t / "table_b4_rod_minus1500fpm.csv",
                              gains = t / "figure4_fcs_gains.csv",
                              schedule = t / "table3_stored_guidance.csv",
                              weights = t / "table2_weights.csv", gear = t / "gear_assumed.csv",
                              landing = t / "landing_limits.csv";
  SimModel m{
      tables::LoadVehicle(vehicle),
      tables::TrimTable::Load({trim_0, trim_descending, trim_climbing}),
      fcs::LoadFcsGains(gains),
      guidance::GuidanceSchedule::LoadTable3(schedule),
      guidance::LoadTable2(weights),
      tables::LoadGear(gear),
      {},
      {},
      {},
      {vehicle, trim_0, trim_descending, trim_climbing, gains, schedule, weights, gear, landing}};
  m.aero_constants = {m.vehicle.mass_kg, m.vehicle.iyy_kgm2, units::kGravity_mps2};
  m.landing = MakeLandingCriteria(tables::LoadLandingLimits(landing), m.gear, m.vehicle.mass_kg,
                                  units::kGravity_mps2);
  m.limits = {m.vehicle.de_min_cm, m.vehicle.de_max_cm, m.vehicle.dc_min_cm, m.vehicle.dc_max_cm};
  return m;
}

}  // namespace vtol::sim
