// The YHC-1A as an ODE rigid body held in the vertical plane by a Plane2D joint, under ODE
// gravity. This is the only code that knows ODE's world frame: X downrange, Y up, pitch
// about +Z; it converts to and from the report's frame (x downrange, z down) here.
//
// The ODE world is a workspace: each step copies the body's RigidBodyState (and the mass)
// into it, steps, and copies the result out, so the state alone determines the run.
#pragma once

#include <memory>
#include <optional>

#include "aero/body_axes.h"
#include "plant/kinematics.h"
#include "plant/plant.h"
#include "plant/plant_state.h"
#include "tables/gear.h"

namespace vtol::plant {

// The body state at `start` (the quaternion as dQFromAxisAndAngle gives it).
RigidBodyState RigidBodyStateAt(const Kinematics& start);
// The report-frame kinematics of a body state.
Kinematics RigidBodyKinematics(const RigidBodyState& s);

class RigidBodyPlant final : public Plant {
 public:
  // With gear, the fore and aft tyres collide with the runway plane (height 0) through
  // ODE contacts: a spring-damper normal force and Coulomb friction.
  // ODE's body holds `workspace_mass_kg` while in the air (a constant of the model, e.g.
  // Table B-I's mass, so that a restored run steps exactly as the uninterrupted one).
  RigidBodyPlant(double workspace_mass_kg, double iyy_kgm2, double gravity_mps2,
                 const std::optional<tables::GearData>& gear = std::nullopt);
  ~RigidBodyPlant();
  RigidBodyPlant(const RigidBodyPlant&) = delete;
  RigidBodyPlant& operator=(const RigidBodyPlant&) = delete;

  PlantState Start(const Kinematics& start) const override;

  // Applies the aerodynamic force (body axes) and pitching moment for one step of dt_s to
  // a body of mass_kg (fuel burn, eq. 26; the pitch inertia stays that of Table B-I) and
  // advances it with ODE's integrator, then removes any out-of-plane drift.
  void Step(const aero::BodyVector& force_body_N, double moment_Nm, double mass_kg, double dt_s,
            PlantState& s);
  void Step(const PlantInput& in, double mass_kg, double dt_s, PlantState& s) override {
    Step(in.force_body_N, in.moment_Nm, mass_kg, dt_s, s);
  }

 private:
  struct OdeObjects;
  void CopyIn(const RigidBodyState& s);
  void SetMass(double mass_kg);
  void CollideWithRunway(double dt_s);
  GroundContact MeasureGround(const Kinematics& k) const;

  std::unique_ptr<OdeObjects> ode_;
  double workspace_mass_kg_;
  double iyy_kgm2_;
  std::optional<tables::GearData> gear_;
  double ode_mass_kg_;  // the mass the ODE body holds (NaN before the first step)
};

}  // namespace vtol::plant
