#include "plant/rigid_body.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <mutex>

#include "plant/gear_geometry.h"

namespace vtol::plant {
namespace {

std::string FormatOdeMessage(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  return "ODE " + std::to_string(errnum) + ": " + text;
}

// ODE's default error and debug handlers print and then call exit() or abort(): a
// failed internal assertion (e.g. normalising a quaternion that went non-finite) would
// kill the process before the run could report anything. Ours throw instead, and the
// run ends with a named status (sim/health.h); ODE's documentation requires that these
// handlers not return.
[[noreturn]] void ThrowOdeError(int errnum, const char* msg, va_list ap) {
  throw PhysicsEngineError(FormatOdeMessage(errnum, msg, ap));
}

// ODE's messages are warnings it continues after: shown on stderr.
void PrintOdeMessage(int errnum, const char* msg, va_list ap) {
  std::fprintf(stderr, "vtolsim: warning: %s\n", FormatOdeMessage(errnum, msg, ap).c_str());
}

// ODE's library-wide initialisation must happen once per process, before any world
// exists, and each thread using ODE needs its own data (table4 runs scenes in threads).
void EnsureOdeReadyForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(ThrowOdeError);
    dSetDebugHandler(ThrowOdeError);
    dSetMessageHandler(PrintOdeMessage);
    dInitODE2(0);
  });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

}  // namespace

// At most this many runway contacts at once (one per tyre, with room to spare).
constexpr int kMaxContacts = 8;
// A sphere meets the plane only when its bottom is at or below it: with the lowest tyre
// this far above the runway dCollide is certain to find nothing, and is not asked.
constexpr double kCertainlyClear_m = 0.5;

struct RigidBodyPlant::OdeObjects {
  dThreadingImplementationID threading = nullptr;
  dWorldID world = nullptr;
  dBodyID body = nullptr;
  dJointID plane = nullptr;
  // Ground contact (only with gear).
  dSpaceID space = nullptr;
  dGeomID runway = nullptr;
  dGeomID tyres[2] = {nullptr, nullptr};
  dJointGroupID contacts = nullptr;
  dJointFeedback feedback[kMaxContacts] = {};
  int contact_count = 0;
  ~OdeObjects() {
    if (contacts) dJointGroupDestroy(contacts);
    for (dGeomID t : tyres) {
      if (t) dGeomDestroy(t);
    }
    if (runway) dGeomDestroy(runway);
    if (space) dSpaceDestroy(space);
    if (plane) dJointDestroy(plane);
    if (body) dBodyDestroy(body);
    if (world) dWorldDestroy(world);
    if (threading) dThreadingFreeImplementation(threading);
  }
};

RigidBodyState RigidBodyStateAt(const Kinematics& start) {
  // Report (x, z down, theta nose-up) -> ODE (X, Y up, rotation about +Z).
  RigidBodyState s;
  s.position_m = {start.x_m, -start.z_m, 0};
  s.linear_velocity_mps = {start.vx_mps, -start.vz_mps, 0};
  dQFromAxisAndAngle(s.quaternion.data(), 0, 0, 1, start.theta_rad);
  s.angular_velocity_radps = {0, 0, start.q_radps};
  return s;
}

Kinematics RigidBodyKinematics(const RigidBodyState& s) {
  // A pure pitch (w, 0, 0, z) = (cos theta/2, 0, 0, sin theta/2) up to its norm, which
  // atan2 does not see; the sign of w is the quaternion's double cover.
  const double w = s.quaternion[0], z = s.quaternion[3];
  const auto& p = s.position_m;
  const auto& v = s.linear_velocity_mps;
  return {p[0],
          -p[1],
          v[0],
          -v[1],
          2 * std::atan2(w < 0 ? -z : z, std::abs(w)),
          s.angular_velocity_radps[2]};
}

RigidBodyPlant::RigidBodyPlant(double workspace_mass_kg, double iyy_kgm2, double gravity_mps2,
                               const std::optional<tables::GearData>& gear)
    : ode_(std::make_unique<OdeObjects>()),
      workspace_mass_kg_(workspace_mass_kg),
      iyy_kgm2_(iyy_kgm2),
      gear_(gear),
      ode_mass_kg_(std::numeric_limits<double>::quiet_NaN()) {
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
  ode_->plane = dJointCreatePlane2D(ode_->world, nullptr);
  dJointAttach(ode_->plane, ode_->body, nullptr);
  if (gear_) {
    ode_->space = dSimpleSpaceCreate(nullptr);
    ode_->runway = dCreatePlane(ode_->space, 0, 1, 0, 0);  // Y = 0, normal up
    const double xs[2] = {gear_->fore_x_m, gear_->aft_x_m};
    for (int i = 0; i < 2; ++i) {
      ode_->tyres[i] = dCreateSphere(ode_->space, gear_->wheel_radius_m);
      dGeomSetBody(ode_->tyres[i], ode_->body);
      // Body axes: x forward, Y up = -(report body z); the sphere's bottom is the tyre's.
      dGeomSetOffsetPosition(ode_->tyres[i], xs[i], -(gear_->z_m - gear_->wheel_radius_m), 0);
    }
    ode_->contacts = dJointGroupCreate(0);
  }
}

PlantState RigidBodyPlant::Start(const Kinematics& start) const {
  PlantState s;
  s.body = RigidBodyStateAt(start);
  s.ground = MeasureGround(RigidBodyKinematics(s.body));  // no contacts yet
  return s;
}

void RigidBodyPlant::CollideWithRunway(double dt_s) {
  ode_->contact_count = 0;
  // Spring-damper normal force through ODE's soft-contact parameters (ODE manual,
  // "Soft constraint and constraint force mixing"): ERP = h k / (h k + c), CFM = 1 / (h k + c).
  const double hk = dt_s * gear_->stiffness_N_per_m;
  const double erp = hk / (hk + gear_->damping_Ns_per_m);
  const double cfm = 1.0 / (hk + gear_->damping_Ns_per_m);
  for (dGeomID tyre : ode_->tyres) {
    dContactGeom geom[2];
    const int n = dCollide(tyre, ode_->runway, 2, geom, sizeof(dContactGeom));
    for (int i = 0; i < n && ode_->contact_count < kMaxContacts; ++i) {
      dContact c{};
      c.geom = geom[i];
      c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
      c.surface.mu = gear_->friction;
      c.surface.soft_erp = erp;
      c.surface.soft_cfm = cfm;
      dJointID j = dJointCreateContact(ode_->world, ode_->contacts, &c);
      dJointAttach(j, ode_->body, nullptr);
      dJointSetFeedback(j, &ode_->feedback[ode_->contact_count++]);
    }
  }
}

GroundContact RigidBodyPlant::MeasureGround(const Kinematics& k) const {
  GroundContact g;
  if (!gear_) return g;
  const double lowest_m = LowestTyreHeight(k, *gear_);
  for (int i = 0; i < ode_->contact_count; ++i) g.load_N += ode_->feedback[i].f1[1];
  g.touching = ode_->contact_count > 0;
  g.penetration_m = std::max(0.0, -lowest_m);
  g.clearance_m = std::max(0.0, lowest_m);
  return g;
}

RigidBodyPlant::~RigidBodyPlant() = default;

void RigidBodyPlant::SetMass(double mass_kg) {
  // The mass changes every step (eq. 26) and only it: given the same value ODE would hold
  // the same mass, so it is given only a new one.
  if (mass_kg == ode_mass_kg_) return;
  dMass m;  // zeroed by its constructor
  // Only the inertia about body Z (pitch) matters; the plane joint removes the others.
  if (mass_kg > 0) {
    // What dMassSetParameters fills in, without its dMassCheck (a Cholesky factorisation
    // that would cost a fifth of the step): a positive mass and a constant, positive
    // diagonal inertia about the c.g. are what it checks.
    m.mass = mass_kg;
    m.I[0] = m.I[5] = m.I[10] = iyy_kgm2_;
  } else {
    dMassSetParameters(&m, mass_kg, 0, 0, 0, iyy_kgm2_, iyy_kgm2_, iyy_kgm2_, 0, 0, 0);
  }
  dBodySetMass(ode_->body, &m);
  ode_mass_kg_ = mass_kg;
}

void RigidBodyPlant::CopyIn(const RigidBodyState& s) {
  dBodySetPosition(ode_->body, s.position_m[0], s.position_m[1], s.position_m[2]);
  dBodySetQuaternion(ode_->body, s.quaternion.data());  // normalises its copy
  dBodySetLinearVel(ode_->body, s.linear_velocity_mps[0], s.linear_velocity_mps[1],
                    s.linear_velocity_mps[2]);
  dBodySetAngularVel(ode_->body, s.angular_velocity_radps[0], s.angular_velocity_radps[1],
                     s.angular_velocity_radps[2]);
}

void RigidBodyPlant::Step(const aero::BodyVector& force_body_N, double moment_Nm, double mass_kg,
                          double dt_s, PlantState& s) {
  CopyIn(s.body);
  // The mass burns down every step (eq. 26), and giving ODE a new mass costs a Cholesky
  // check and an inverse of the inertia (a fifth of the step). In the air the body moves
  // only under gravity, the aero force and the pitching moment, and the pitch inertia is
  // constant, so ODE keeps one workspace mass m_w and the force is applied as F m_w / m:
  // the same accelerations, F/m and g. The runway's contact forces act on the real mass, so
  // it is set whenever the tyres may touch (and a mass <= 0 goes to ODE to be refused).
  const bool may_touch =
      gear_ && LowestTyreHeight(RigidBodyKinematics(s.body), *gear_) <= kCertainlyClear_m;
  const bool real_mass = may_touch || !(mass_kg > 0);
  SetMass(real_mass ? mass_kg : workspace_mass_kg_);
  const double scale = real_mass ? 1.0 : workspace_mass_kg_ / mass_kg;
  // Body z is down in the report, body Y is up in ODE.
  dBodyAddRelForce(ode_->body, force_body_N.x * scale, -force_body_N.z * scale, 0);
  dBodyAddRelTorque(ode_->body, 0, 0, moment_Nm);
  if (may_touch) CollideWithRunway(dt_s);
  dWorldStep(ode_->world, dt_s);

  // Copy out, realigned as ODE's demo_plane2d does: the joint holds the plane only to the
  // solver's tolerance, so keep the rotation a pure pitch and the motion exactly in the
  // plane. The quaternion is kept as it is here; the next CopyIn normalises it.
  const dReal* quat = dBodyGetQuaternion(ode_->body);
  s.body.quaternion = {quat[0], 0, 0, quat[3]};
  const dReal* w = dBodyGetAngularVel(ode_->body);
  s.body.angular_velocity_radps = {0, 0, w[2]};
  const dReal* p = dBodyGetPosition(ode_->body);
  s.body.position_m = {p[0], p[1], 0};
  const dReal* v = dBodyGetLinearVel(ode_->body);
  s.body.linear_velocity_mps = {v[0], v[1], 0};
  if (gear_) {
    s.ground = MeasureGround(RigidBodyKinematics(s.body));  // the contact forces of this step
    dJointGroupEmpty(ode_->contacts);
  }
}

Kinematics KinematicsOf(PlantModel model, const PlantState& s) {
  return model == PlantModel::kRigid ? RigidBodyKinematics(s.body) : s.point;
}

}  // namespace vtol::plant
