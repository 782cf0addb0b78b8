#include "sim/flight_rates.h"

#include "plant/rigid_body_rates.h"

namespace vtol::sim {

FlightRates ComputeFlightRates(const SimModel& model, const SceneDef& scene,
                               const guidance::GuidanceModel& guidance,
                               const plant::Kinematics& kin, const SimState& state,
                               const ControlOverride& override_controls) {
  FlightRates r;
  r.signals = EvaluateSignals(model, scene, guidance, kin, state);
  StepSignals& s = r.signals;
  if (override_controls.de_cm || override_controls.dc_cm) {
    s.loads = AeroLoads(model, scene, kin, s.v_air_mps,
                        override_controls.de_cm.value_or(s.controls.de_cm),
                        override_controls.dc_cm.value_or(s.controls.dc_cm), state.mass_kg);
  }
  r.kin = plant::RigidBodyRates(kin, s.loads.force_N, s.loads.moment_Nm, state.mass_kg,
                                model.vehicle.iyy_kgm2, model.aero_constants.gravity_mps2);
  r.fcs = s.controls.rate;
  return r;
}

}  // namespace vtol::sim
