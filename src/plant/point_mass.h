// The simple models the guidance was designed on (TR-64 "Simplified Model of Controlled
// Vehicle"): a point moving in the vertical plane whose velocity is the commanded one,
// eqs. (1)-(2), either at once or through a first-order lag of time constant tau.
#pragma once

#include "plant/plant.h"

namespace vtol::plant {

class PointMassPlant final : public Plant {
 public:
  // lag_s = 0: the perfect autopilot of eqs. (1)-(2); lag_s > 0: dV/dt = (V_c - V) / lag_s.
  PointMassPlant(const Kinematics& start, double lag_s);

  Kinematics State() const override { return state_; }
  void SetMass(double) override {}  // mass does not enter eqs. (1)-(3)
  void Step(const PlantInput& in, double dt_s) override;
  GroundContact Ground() const override;

 private:
  Kinematics state_;
  double lag_s_;
};

}  // namespace vtol::plant
