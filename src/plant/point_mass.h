// The simple models the guidance was designed on (TR-64 "Simplified Model of Controlled
// Vehicle"): a point moving in the vertical plane whose velocity is the commanded one,
// eqs. (1)-(2), either at once or through a first-order lag of time constant tau.
#pragma once

#include "plant/plant.h"

namespace vtol::plant {

class PointMassPlant final : public Plant {
 public:
  // lag_s = 0: the perfect autopilot of eqs. (1)-(2); lag_s > 0: dV/dt = (V_c - V) / lag_s.
  explicit PointMassPlant(double lag_s) : lag_s_(lag_s) {}

  PlantState Start(const Kinematics& start) const override;
  // The mass does not enter eqs. (1)-(3).
  void Step(const PlantInput& in, double mass_kg, double dt_s, PlantState& s) override;

 private:
  double lag_s_;
};

// The runway contact of a point: it touches when its height reaches 0.
GroundContact PointMassGround(const Kinematics& k);

}  // namespace vtol::plant
