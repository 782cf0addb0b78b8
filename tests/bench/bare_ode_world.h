// A bare ODE world with one body of the YHC-1A's mass and pitch inertia in a Plane2D joint,
// the near-trim loads of eqs. (20)-(25) at the trim controls worked out from the body's
// state applied each step, and dWorldStep: the floor the benchmarks measure vtolsim against.
// Set up as plant/rigid_body.cpp sets up its world, without gear.
#pragma once

#include <ode/ode.h>

#include <cmath>

#include "aero/near_trim.h"
#include "io/vehicle_file.h"
#include "sim/model.h"

namespace vtol::bench {

inline const sim::SimModel& Model() {
  static const sim::SimModel model = io::LoadDefaultModel(VTOL_BENCH_DATA_DIR);
  return model;
}

class BareOdeWorld {
 public:
  BareOdeWorld() {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    world_ = dWorldCreate();
    threading_ = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                         threading_);
    const double g = Model().aero_constants.gravity_mps2;
    dWorldSetGravity(world_, 0, -g, 0);
    dWorldSetLinearDamping(world_, 0);
    dWorldSetAngularDamping(world_, 0);
    dWorldSetAutoDisableFlag(world_, 0);
    body_ = dBodyCreate(world_);
    const double iyy = Model().vehicle.iyy_kgm2;
    mass_kg_ = Model().vehicle.mass_kg;
    dMass m;
    dMassSetParameters(&m, mass_kg_, 0, 0, 0, iyy, iyy, iyy, 0, 0, 0);
    dBodySetMass(body_, &m);
    dBodySetPosition(body_, -3500, 300, 0);
    dBodySetLinearVel(body_, 25, 0, 0);
    plane_ = dJointCreatePlane2D(world_, nullptr);
    dJointAttach(plane_, body_, nullptr);
  }
  ~BareOdeWorld() {
    dJointDestroy(plane_);
    dBodyDestroy(body_);
    dWorldDestroy(world_);
    dThreadingFreeImplementation(threading_);
  }
  BareOdeWorld(const BareOdeWorld&) = delete;
  BareOdeWorld& operator=(const BareOdeWorld&) = delete;

  // The same aero as a step's (still air, the trim controls of the velocity), then ODE.
  void Step(double dt_s) {
    const dReal* v = dBodyGetLinearVel(body_);
    const dReal* r = dBodyGetRotation(body_);
    const dReal* w = dBodyGetAngularVel(body_);
    const aero::EarthVector v_mps{v[0], -v[1]};  // report frame: z down
    const tables::TrimPoint trim = Model().trim.Lookup(v_mps.x, v_mps.z).trim;
    const aero::NearTrimLoads loads = aero::ComputeNearTrimLoads(
        Model().trim, Model().aero_constants,
        {v_mps, v_mps, std::atan2(r[4], r[0]), w[2], trim.de_o_cm, trim.dc_o_cm, mass_kg_});
    dBodyAddRelForce(body_, loads.force_N.x, -loads.force_N.z, 0);
    dBodyAddRelTorque(body_, 0, 0, loads.moment_Nm);
    dWorldStep(world_, dt_s);
  }

 private:
  dThreadingImplementationID threading_ = nullptr;
  dWorldID world_ = nullptr;
  dBodyID body_ = nullptr;
  dJointID plane_ = nullptr;
  double mass_kg_ = 0;
};

}  // namespace vtol::bench
