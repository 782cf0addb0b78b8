#include "sim/health.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "base/units.h"
#include "plant/gear_geometry.h"

namespace vtol::sim {
namespace {

// Diverged: magnitudes no rotorcraft flight reaches. A transport rotorcraft's limit
// manoeuvring load factor is 3.5 g (14 CFR 29.337); the tables stop at 140 kt (72 m/s).
constexpr double kMaxLoadFactor = 20;         // |aero force| / reference weight
constexpr double kMaxPitchAccel_radps2 = 20;  // |M| / Iyy
constexpr double kMaxSpeed_mps = 200;         // |V|, inertial
constexpr double kMaxPitchRate_radps = 5;     // |q|, about 290 deg/s
constexpr double kMaxDistance_m = 1e5;        // |x|, |h|
// Left the envelope: finite, but beyond what the near-trim model of eqs. (20)-(25) could
// describe, linearised about trims at most a few degrees from level.
constexpr double kMaxPitch_rad = 60 * units::kRadPerDeg;
constexpr double kMaxAirspeed_mps = 100;  // 1.4 times the tables' top speed
constexpr double kMaxHeight_m = 3000;     // twelve times the approach's start height

bool AllFinite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// The length of a finite vector: no need for hypot's care of overflow, at a fifth of its cost.
double Norm(double x, double z) {
  return std::sqrt(x * x + z * z);
}

}  // namespace

const char* ToString(Fault f) {
  switch (f) {
    case Fault::kDiverged:
      return "diverged";
    case Fault::kGroundImpact:
      return "ground-impact";
    case Fault::kLeftEnvelope:
      return "left-envelope";
  }
  return "?";
}

std::optional<HealthFault> CheckHealth(const HealthInput& in) {
  const plant::Kinematics& k = in.kin;
  auto fault = [&](Fault kind, const std::string& what) {
    return HealthFault{kind, fmt::format("{} at t = {:.2f} s", what, in.t_s)};
  };
  // mj_checkPos / mj_checkVel: the state itself.
  if (!AllFinite({k.x_m, k.z_m, k.vx_mps, k.vz_mps, k.theta_rad, k.q_radps})) {
    return fault(Fault::kDiverged, "the state became non-finite");
  }
  if (!(in.mass_kg > 0)) {
    return fault(Fault::kDiverged, fmt::format("the mass reached {:.1f} kg", in.mass_kg));
  }
  const double speed = Norm(k.vx_mps, k.vz_mps);
  if (speed > kMaxSpeed_mps) {
    return fault(Fault::kDiverged, fmt::format("the speed reached {:.4g} m/s", speed));
  }
  if (std::abs(k.q_radps) > kMaxPitchRate_radps) {
    return fault(Fault::kDiverged,
                 fmt::format("the pitch rate reached {:.4g} deg/s", k.q_radps * units::kDegPerRad));
  }
  if (std::max(std::abs(k.x_m), std::abs(k.z_m)) > kMaxDistance_m) {
    return fault(Fault::kDiverged,
                 fmt::format("the position reached x = {:.4g} m, h = {:.4g} m", k.x_m, -k.z_m));
  }
  // mj_checkAcc: the loads about to be applied.
  if (!AllFinite({in.force_N.x, in.force_N.z, in.moment_Nm})) {
    return fault(Fault::kDiverged, "the aerodynamic loads became non-finite");
  }
  const double load_factor = Norm(in.force_N.x, in.force_N.z) / in.reference_weight_N;
  if (load_factor > kMaxLoadFactor) {
    return fault(Fault::kDiverged,
                 fmt::format("the aerodynamic force reached {:.4g} times the weight", load_factor));
  }
  const double pitch_accel = std::abs(in.moment_Nm) / in.iyy_kgm2;
  if (pitch_accel > kMaxPitchAccel_radps2) {
    return fault(Fault::kDiverged,
                 fmt::format("the pitching moment reached {:.4g} rad/s^2", pitch_accel));
  }
  // The runway, for a run that does not mean to land.
  if (in.runway_is_obstacle) {
    const bool gear_may_reach = in.gear && -k.z_m <= plant::GearReach(*in.gear);
    const double lowest_m = gear_may_reach ? plant::LowestTyreHeight(k, *in.gear) : -k.z_m;
    if (lowest_m <= 0) {
      return fault(Fault::kGroundImpact,
                   fmt::format("the aircraft met the runway at x = {:.1f} m, V_z = {:.2f} m/s",
                               k.x_m, k.vz_mps));
    }
  }
  // The flight envelope of the model.
  if (std::abs(k.theta_rad) > kMaxPitch_rad) {
    return fault(Fault::kLeftEnvelope, fmt::format("the pitch attitude reached {:.1f} deg",
                                                   k.theta_rad * units::kDegPerRad));
  }
  const double airspeed = Norm(in.v_air_mps.x, in.v_air_mps.z);
  if (airspeed > kMaxAirspeed_mps) {
    return fault(Fault::kLeftEnvelope, fmt::format("the airspeed reached {:.1f} m/s", airspeed));
  }
  if (-k.z_m > kMaxHeight_m) {
    return fault(Fault::kLeftEnvelope, fmt::format("the height reached {:.0f} m", -k.z_m));
  }
  return std::nullopt;
}

}  // namespace vtol::sim
