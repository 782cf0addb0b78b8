// The controls once the gear is on the runway (our choice; TR-64 stops at start-flare): the
// FCS integrators hold, the pitch loop of eqs. (30)-(31) follows an attitude command eased
// from the contact attitude to level (fore and aft tyres at one height), and the collective
// is lowered at a steady rate to its stop. Without the easing the aft wheels, which touch
// first at the hover trim's 9 degrees nose-up, let the nose slam down.
#pragma once

#include <algorithm>
#include <cmath>

#include "fcs/control_law.h"
#include "fcs/gains.h"

namespace vtol::fcs {

struct WeightOnWheels {
  double contact_t_s = 0;        // first runway contact
  double contact_theta_rad = 0;  // attitude then
  double contact_de_cm = 0;      // controls then
  double contact_dc_cm = 0;
  double collective_lowering_cm_per_s = 1.5;
  double derotation_radps = 0.035;  // 2 deg/s
};

// The collective lowered at its steady rate from the contact's to its stop.
inline double LoweredCollective(const ControlLimits& limits, const WeightOnWheels& w, double t_s) {
  return std::max(limits.dc_min_cm,
                  w.contact_dc_cm - w.collective_lowering_cm_per_s * (t_s - w.contact_t_s));
}

inline FcsOutput WeightOnWheelsControls(const FcsGains& g, const ControlLimits& limits,
                                        const WeightOnWheels& w, double t_s, double theta_rad,
                                        double q_radps) {
  const double since_s = t_s - w.contact_t_s;
  const double ease_rad = std::min(std::abs(w.contact_theta_rad), w.derotation_radps * since_s);
  const double theta_c_rad = w.contact_theta_rad - std::copysign(ease_rad, w.contact_theta_rad);
  FcsOutput out;
  out.theta_error_rad = theta_c_rad - theta_rad - g.t_q_s * q_radps;
  out.de_unsaturated_cm = w.contact_de_cm + g.k_theta_cm_per_rad * out.theta_error_rad;
  out.de_cm = std::clamp(out.de_unsaturated_cm, limits.de_min_cm, limits.de_max_cm);
  out.dc_cm = out.dc_unsaturated_cm = LoweredCollective(limits, w, t_s);
  return out;  // rate = 0: the integrators hold
}

// How much of the collective's travel above its stop is left at t_s: 1 at the contact, 0
// once it is down (the rotor's thrust, and with it its response to gusts, going with it).
inline double CollectiveLeft(const ControlLimits& limits, const WeightOnWheels& w, double t_s) {
  const double travel_cm = w.contact_dc_cm - limits.dc_min_cm;
  if (!(travel_cm > 0)) return 0;
  return (LoweredCollective(limits, w, t_s) - limits.dc_min_cm) / travel_cm;
}

}  // namespace vtol::fcs
