// The YHC-1A as an ODE rigid body held in the vertical plane by a Plane2D joint, under ODE
// gravity. This is the only code that knows ODE's world frame: X downrange, Y up, pitch
// about +Z; it converts to and from the report's frame (x downrange, z down) here.
#pragma once

#include <memory>

#include "aero/body_axes.h"
#include "plant/kinematics.h"
#include "plant/plant.h"

namespace vtol::plant {

class RigidBodyPlant final : public Plant {
 public:
  RigidBodyPlant(double mass_kg, double iyy_kgm2, double gravity_mps2, const Kinematics& start);
  ~RigidBodyPlant();
  RigidBodyPlant(const RigidBodyPlant&) = delete;
  RigidBodyPlant& operator=(const RigidBodyPlant&) = delete;

  Kinematics State() const override;
  PlaneResidual Residual() const override;

  // Sets the body's mass (fuel burn, eq. 26); the pitch inertia stays that of Table B-I.
  void SetMass(double mass_kg) override;

  // Applies the aerodynamic force (body axes) and pitching moment for one step of dt_s and
  // advances the body with ODE's integrator, then removes any out-of-plane drift.
  void Step(const aero::BodyVector& force_body_N, double moment_Nm, double dt_s);
  void Step(const PlantInput& in, double dt_s) override {
    Step(in.force_body_N, in.moment_Nm, dt_s);
  }

 private:
  struct OdeObjects;
  std::unique_ptr<OdeObjects> ode_;
  double iyy_kgm2_;
};

}  // namespace vtol::plant
