// What a step costs against the physics engine and the aerodynamics alone: a bare ODE world
// with one body of the YHC-1A's mass and pitch inertia in a Plane2D joint, the near-trim
// loads of eqs. (20)-(25) at the trim controls worked out from the body's state and applied
// each step, and dWorldStep - the floor under BM_Step (which adds guidance, FCS, fuel burn,
// the health check and its complete state).
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <memory>

#include "bare_ode_world.h"
#include "io/scene_file.h"
#include "sim/simulation.h"

namespace {

using vtol::bench::BareOdeWorld;
using vtol::bench::Model;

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
