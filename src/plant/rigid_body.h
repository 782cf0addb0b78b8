// The YHC-1A as an ODE rigid body held in the vertical plane by a Plane2D joint, under ODE
// gravity. This is the only code that knows ODE's world frame: X downrange, Y up, pitch
// about +Z; it converts to and from the report's frame (x downrange, z down) here.
#pragma once

#include <memory>
#include <optional>

#include "aero/body_axes.h"
#include "plant/kinematics.h"
#include "plant/plant.h"
#include "tables/gear.h"

namespace vtol::plant {

class RigidBodyPlant final : public Plant {
 public:
  // With gear, the fore and aft tyres collide with the runway plane (height 0) through
  // ODE contacts: a spring-damper normal force and Coulomb friction.
  RigidBodyPlant(double mass_kg, double iyy_kgm2, double gravity_mps2, const Kinematics& start,
                 const std::optional<tables::GearData>& gear = std::nullopt);
  ~RigidBodyPlant();
  RigidBodyPlant(const RigidBodyPlant&) = delete;
  RigidBodyPlant& operator=(const RigidBodyPlant&) = delete;

  Kinematics State() const override;
  PlaneResidual Residual() const override;
  GroundContact Ground() const override { return ground_; }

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
  void CollideWithRunway(double dt_s);
  GroundContact MeasureGround() const;

  std::unique_ptr<OdeObjects> ode_;
  double iyy_kgm2_;
  std::optional<tables::GearData> gear_;
  GroundContact ground_;
};

}  // namespace vtol::plant
