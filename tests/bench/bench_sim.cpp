// Simulation cost: one fixed step (guidance, FCS, aero, ODE) and a whole nominal approach
// to start-flare. Reports the run's speed as a multiple of real time.
#include <benchmark/benchmark.h>

#include <memory>

#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "sim/batch.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace {

const vtol::sim::SimModel& Model() {
  static const vtol::sim::SimModel model = vtol::io::LoadDefaultModel(VTOL_BENCH_DATA_DIR);
  return model;
}

vtol::sim::SceneDef Scene(const char* name) {
  return vtol::io::LoadScene(std::string(VTOL_BENCH_DATA_DIR) + "/scenes/" + name);
}

// One step of the loop; the approach restarts (untimed) before it reaches the stop range.
void BM_Step(benchmark::State& state) {
  const auto scene = Scene("run11-high50.toml");
  auto sim = std::make_unique<vtol::sim::Simulation>(Model(), scene);
  for (auto _ : state) {
    if (sim->signals().kin.x_m > -700) {
      state.PauseTiming();
      sim = std::make_unique<vtol::sim::Simulation>(Model(), scene);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(sim->Step());
  }
}
BENCHMARK(BM_Step);

void BM_NominalApproach(benchmark::State& state) {
  const auto scene = Scene("run10-nominal.toml");
  double flight_s = 0;
  for (auto _ : state) {
    const auto r = vtol::sim::RunScene(Model(), scene);
    flight_s = r.terminal.t_s;
    benchmark::DoNotOptimize(r.terminal.errors.dh_m);
  }
  state.counters["flight_s"] = flight_s;
  // Simulated seconds per wall second.
  state.counters["x_real_time"] = benchmark::Counter(
      flight_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NominalApproach)->Unit(benchmark::kMillisecond);

// The approach to touchdown calm (the baseline of the same run), in moderate turbulence,
// and on noisy navigation: what the disturbances cost a run, as the ratio of the first's
// time to these.
void BM_Landing(benchmark::State& state, const char* scene_file) {
  const auto scene = Scene(scene_file);
  long steps = 0;
  for (auto _ : state) {
    const auto r = vtol::sim::RunScene(Model(), scene, vtol::sim::WithoutLog());
    steps = r.steps;
    benchmark::DoNotOptimize(r.steps);
  }
  state.counters["steps"] = static_cast<double>(steps);  // the runs differ in length
}
BENCHMARK_CAPTURE(BM_Landing, calm, "landing.toml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Landing, turbulence, "turbulence-moderate.toml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Landing, navigation_errors, "nav-errors.toml")->Unit(benchmark::kMillisecond);

// Three runs on one worker thread (wall time).
void BM_Table4(benchmark::State& state) {
  std::vector<vtol::sim::SceneDef> scenes;
  for (const char* n : {"run10-nominal.toml", "run11-high50.toml", "run24-updraft5.toml"}) {
    scenes.push_back(Scene(n));
  }
  for (auto _ : state) benchmark::DoNotOptimize(vtol::sim::RunScenes(Model(), scenes, 1));
}
BENCHMARK(BM_Table4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
