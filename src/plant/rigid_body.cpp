#include "plant/rigid_body.h"

#include <ode/ode.h>

#include <cmath>
#include <mutex>

namespace vtol::plant {
namespace {

// ODE's library-wide initialisation must happen once per process, before any world
// exists, and each thread using ODE needs its own data (table4 runs scenes in threads).
void EnsureOdeReadyForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

}  // namespace

struct RigidBodyPlant::OdeObjects {
  dThreadingImplementationID threading = nullptr;
  dWorldID world = nullptr;
  dBodyID body = nullptr;
  dJointID plane = nullptr;
  ~OdeObjects() {
    if (plane) dJointDestroy(plane);
    if (body) dBodyDestroy(body);
    if (world) dWorldDestroy(world);
    if (threading) dThreadingFreeImplementation(threading);
  }
};

RigidBodyPlant::RigidBodyPlant(double mass_kg, double iyy_kgm2, double gravity_mps2,
                               const Kinematics& start)
    : ode_(std::make_unique<OdeObjects>()), iyy_kgm2_(iyy_kgm2) {
  EnsureOdeReadyForThisThread();
  ode_->world = dWorldCreate();
  // Each world steps on its own (single-threaded) job scheduler: ODE's shared default one
  // is not safe when worlds in several threads step at once.
  ode_->threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(
      ode_->world, dThreadingImplementationGetFunctions(ode_->threading), ode_->threading);
  dWorldSetGravity(ode_->world, 0, -gravity_mps2, 0);
  // No artificial damping: every force on the body is gravity or the aero model's.
  dWorldSetLinearDamping(ode_->world, 0);
  dWorldSetAngularDamping(ode_->world, 0);
  dWorldSetAutoDisableFlag(ode_->world, 0);
  ode_->body = dBodyCreate(ode_->world);
  SetMass(mass_kg);
  // Report (x, z down, theta nose-up) -> ODE (X, Y up, rotation about +Z).
  dBodySetPosition(ode_->body, start.x_m, -start.z_m, 0);
  dBodySetLinearVel(ode_->body, start.vx_mps, -start.vz_mps, 0);
  dQuaternion q;
  dQFromAxisAndAngle(q, 0, 0, 1, start.theta_rad);
  dBodySetQuaternion(ode_->body, q);
  dBodySetAngularVel(ode_->body, 0, 0, start.q_radps);
  ode_->plane = dJointCreatePlane2D(ode_->world, nullptr);
  dJointAttach(ode_->plane, ode_->body, nullptr);
}

RigidBodyPlant::~RigidBodyPlant() = default;

void RigidBodyPlant::SetMass(double mass_kg) {
  dMass m;
  // Only the inertia about body Z (pitch) matters; the plane joint removes the others.
  dMassSetParameters(&m, mass_kg, 0, 0, 0, iyy_kgm2_, iyy_kgm2_, iyy_kgm2_, 0, 0, 0);
  dBodySetMass(ode_->body, &m);
}

Kinematics RigidBodyPlant::State() const {
  const dReal* p = dBodyGetPosition(ode_->body);
  const dReal* v = dBodyGetLinearVel(ode_->body);
  const dReal* w = dBodyGetAngularVel(ode_->body);
  const dReal* r = dBodyGetRotation(ode_->body);  // 3x4, row-major; column 0 = body X
  return {p[0], -p[1], v[0], -v[1], std::atan2(r[4], r[0]), w[2]};
}

PlaneResidual RigidBodyPlant::Residual() const {
  const dReal* p = dBodyGetPosition(ode_->body);
  const dReal* v = dBodyGetLinearVel(ode_->body);
  const dReal* w = dBodyGetAngularVel(ode_->body);
  return {p[2], v[2], w[0], w[1]};
}

void RigidBodyPlant::Step(const aero::BodyVector& force_body_N, double moment_Nm, double dt_s) {
  // Body z is down in the report, body Y is up in ODE.
  dBodyAddRelForce(ode_->body, force_body_N.x, -force_body_N.z, 0);
  dBodyAddRelTorque(ode_->body, 0, 0, moment_Nm);
  dWorldStep(ode_->world, dt_s);

  // Realign as ODE's demo_plane2d does: the joint holds the plane only to the solver's
  // tolerance, so keep the rotation a pure pitch and the motion exactly in the plane.
  const dReal* quat = dBodyGetQuaternion(ode_->body);
  const double norm = std::hypot(quat[0], quat[3]);
  dQuaternion pitch_only = {quat[0] / norm, 0, 0, quat[3] / norm};
  dBodySetQuaternion(ode_->body, pitch_only);
  const dReal* w = dBodyGetAngularVel(ode_->body);
  dBodySetAngularVel(ode_->body, 0, 0, w[2]);
  const dReal* p = dBodyGetPosition(ode_->body);
  dBodySetPosition(ode_->body, p[0], p[1], 0);
  const dReal* v = dBodyGetLinearVel(ode_->body);
  dBodySetLinearVel(ode_->body, v[0], v[1], 0);
}

}  // namespace vtol::plant
