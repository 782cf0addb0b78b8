// The health check of a run, in the manner of MuJoCo's mj_checkPos/Vel/Acc: before each
// plant step, the state and the loads about to be applied are checked, and a run whose
// numbers have left any meaning ends with a status that says what and when, instead of
// handing the physics engine garbage (which ODE answers by aborting the process).
#pragma once

#include <optional>
#include <string>

#include "aero/body_axes.h"
#include "plant/kinematics.h"
#include "tables/gear.h"

namespace vtol::sim {

enum class Fault {
  kDiverged,      // non-finite or absurd state, loads or mass: the numbers mean nothing
  kGroundImpact,  // a run not flown to touchdown met the runway
  kLeftEnvelope,  // finite, but outside any flight the model describes
};

const char* ToString(Fault f);  // "diverged", "ground-impact", "left-envelope"

struct HealthFault {
  Fault kind;
  std::string reason;  // what was out of bounds, with its value and the time
};

struct HealthInput {
  double t_s = 0;
  plant::Kinematics kin;
  aero::EarthVector v_air_mps;
  aero::BodyVector force_N;  // the aerodynamic loads about to be applied
  double moment_Nm = 0;
  double mass_kg = 0;
  double reference_weight_N = 0;  // Table B-I's mass times g
  double iyy_kgm2 = 0;
  // The runway is an obstacle for runs that do not mean to land (start-flare): every plant
  // meets it with its tyres (geometry from `gear`, at the attitude in `kin`; a point mass's
  // is the trim attitude it is shown at), or with its c.g. when there is no gear.
  bool runway_is_obstacle = false;
  const tables::GearData* gear = nullptr;
};

// The first fault found, or none. Pure: the bounds are constants (docs/MODEL.md).
std::optional<HealthFault> CheckHealth(const HealthInput& in);

}  // namespace vtol::sim
