#include "sim/model.h"

#include "base/units.h"

namespace vtol::sim {

void LoadTableSet(const TableSetFiles& files, SimModel& m) {
  m.trim = tables::TrimTable::Load(files.trim);
  m.weights = guidance::LoadTable2(files.weights);
  m.files.insert(m.files.end(), files.trim.begin(), files.trim.end());
  m.files.push_back(files.weights);
  m.has_stored_guidance = !files.stored_guidance.empty();
  if (m.has_stored_guidance) {
    m.schedule = guidance::GuidanceSchedule::LoadTable3(files.stored_guidance);
    m.files.push_back(files.stored_guidance);
  }
}

void FinishModel(SimModel& m) {
  // The near-trim model of eqs. (20)-(22) linearises about the tables' own mass.
  m.aero_constants = {m.vehicle.reference_mass_kg, m.vehicle.iyy_kgm2, units::kGravity_mps2};
  // The drop tests are of the aircraft as it lands: about its operating mass.
  m.landing =
      MakeLandingCriteria(m.landing_limits, m.gear, m.vehicle.mass_kg, units::kGravity_mps2);
  m.limits = {m.vehicle.de_min_cm, m.vehicle.de_max_cm, m.vehicle.dc_min_cm, m.vehicle.dc_max_cm};
}

}  // namespace vtol::sim
