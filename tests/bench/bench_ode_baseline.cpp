// What a step costs against the physics engine and the aerodynamics alone: a bare ODE world
// with one body of the YHC-1A's mass and pitch inertia in a Plane2D joint, the near-trim
// loads of eqs. (20)-(25) at the trim controls worked out from the body's state and applied
// each step, and dWorldStep - the floor under BM_Step (which adds guidance, FCS, fuel burn,
// the health check and its complete state).
#include <benchmark/benchmark.h>
#include <ode/ode.h>

#include <cmath>
#include <ctime>
#include <memory>

#include "aero/near_trim.h"
#include "io/scene_file.h"
#include "sim/simulation.h"

namespace {

const vtol::sim::SimModel& Model() {
  static const vtol::sim::SimModel model = vtol::sim::LoadModel(VTOL_BENCH_DATA_DIR);
  return model;
}

// Set up as plant/rigid_body.cpp sets up its world, without gear.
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
    const vtol::aero::EarthVector v_mps{v[0], -v[1]};  // report frame: z down
    const vtol::tables::TrimPoint trim = Model().trim.Lookup(v_mps.x, v_mps.z).trim;
    const vtol::aero::NearTrimLoads loads = vtol::aero::ComputeNearTrimLoads(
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

void BM_BareOdeStep(benchmark::State& state) {
  BareOdeWorld world;
  for (auto _ : state) world.Step(0.01);
}
BENCHMARK(BM_BareOdeStep);

// CPU time of this thread: on a shared machine, wall time also counts other processes.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// BM_Step and BM_BareOdeStep interleaved in blocks, in one benchmark, so that both see the
// same machine: the counters are the CPU time per step of each and their ratio.
void BM_StepOverBareOde(benchmark::State& state) {
  const auto scene =
      vtol::io::LoadScene(std::string(VTOL_BENCH_DATA_DIR) + "/scenes/run11-high50.toml");
  auto sim = std::make_unique<vtol::sim::Simulation>(Model(), scene);
  BareOdeWorld world;
  constexpr int kBlock = 1000;
  double sim_s = 0, ode_s = 0;
  long blocks = 0;
  for (auto _ : state) {
    if (sim->signals().kin.x_m > -700) {  // restart before the stop (9,000 steps a run)
      sim = std::make_unique<vtol::sim::Simulation>(Model(), scene);
    }
    const double t0 = ThreadCpuSeconds();
    for (int i = 0; i < kBlock; ++i) {
      (void)sim->signals();  // as BM_Step and the run loop ask for them
      benchmark::DoNotOptimize(sim->Step());
    }
    const double t1 = ThreadCpuSeconds();
    for (int i = 0; i < kBlock; ++i) world.Step(0.01);
    const double t2 = ThreadCpuSeconds();
    sim_s += t1 - t0;
    ode_s += t2 - t1;
    ++blocks;
  }
  const double steps = static_cast<double>(blocks) * kBlock;
  state.counters["step_ns"] = sim_s / steps * 1e9;
  state.counters["bare_ode_ns"] = ode_s / steps * 1e9;
  state.counters["ratio"] = sim_s / ode_s;
}
BENCHMARK(BM_StepOverBareOde)->Unit(benchmark::kMillisecond);

}  // namespace
