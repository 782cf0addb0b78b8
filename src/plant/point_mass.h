// The simple models the guidance was designed on (TR-64 "Simplified Model of Controlled
// Vehicle"): a point moving in the vertical plane whose velocity is the commanded one,
// eqs. (1)-(2), either at once or through a first-order lag of time constant tau.
#pragma once

#include "plant/plant.h"
#include "tables/gear.h"

namespace vtol::plant {

class PointMassPlant final : public Plant {
 public:
  // lag_s = 0: the perfect autopilot of eqs. (1)-(2); lag_s > 0: dV/dt = (V_c - V) / lag_s.
  // `gear` only places the tyres that meet the runway (PointMassGround): no gear forces act.
  PointMassPlant(double lag_s, const tables::GearData& gear) : lag_s_(lag_s), gear_(gear) {}

  PlantState Start(const Kinematics& start) const override;
  // The mass does not enter eqs. (1)-(3).
  void Step(const PlantInput& in, double mass_kg, double dt_s, PlantState& s) override;

 private:
  double lag_s_;
  tables::GearData gear_;
};

// The runway contact of a point mass, by the rigid body's criterion: it touches when the
// lowest tyre of `gear` would, at the attitude it is shown at (the trim theta_o of its
// velocity), i.e. when its c.g. comes down to the gear's height. It bears no load.
GroundContact PointMassGround(const Kinematics& k, const tables::GearData& gear);

}  // namespace vtol::plant
