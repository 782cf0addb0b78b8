// Studies at scale, in one process on every core: 1,000 Monte Carlo cases to start-flare
// (studies/mc1000.toml) against the bare-ODE anchor - as many steps of bare ODE worlds
// (bare_ode_world.h), one per core, measured in the same run - and 10,000 cases of the same
// dispersion flown on to touchdown (scenes/landing.toml): wall time, cases per second per
// core, peak RSS. Run one at a time: vtol_bench --benchmark_filter=MonteCarlo1000.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "bare_ode_world.h"
#include "base/checked_file.h"
#include "study/run_study.h"
#include "study/study_results.h"
#include "study/study_statistics.h"

namespace {

namespace fs = std::filesystem;
using vtol::bench::BareOdeWorld;
using vtol::bench::Model;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

fs::path TempDirectory() {
  std::string name = (fs::temp_directory_path() / "vtolsim-bench.XXXXXX").string();
  if (!::mkdtemp(name.data())) std::abort();
  return name;
}

// `steps` bare ODE steps, shared out over `threads` worlds flown at once.
double BareOdeSeconds(long steps, unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < threads; ++t) {
    workers.emplace_back([steps, threads] {
      BareOdeWorld world;
      for (long i = 0; i < steps / static_cast<long>(threads); ++i) world.Step(0.01);
    });
  }
  for (std::thread& w : workers) w.join();
  return Seconds(start);
}

// Flies the study whole (rows, stats.json, envelope.csv) into a temporary directory; returns
// the wall time and adds the steps flown.
double FlyStudy(const vtol::study::StudySpec& spec, const std::vector<std::string>& settings,
                long& steps) {
  const fs::path dir = TempDirectory();
  const auto start = std::chrono::steady_clock::now();
  const vtol::study::StudyInputs study = vtol::study::PrepareStudy(VTOL_BENCH_DATA_DIR, spec, settings);
  vtol::study::RunStudy(study.model, study, {}, dir, 0, nullptr);
  vtol::study::WriteStudyResults(dir, study.model, VTOL_BENCH_DATA_DIR, study, {});
  const double seconds = Seconds(start);
  const vtol::base::ColumnTable cases = vtol::study::ReadCases(dir / "cases.csv");
  for (const double s : cases.numbers[*cases.Find("steps")]) steps += static_cast<long>(s);
  fs::remove_all(dir);
  return seconds;
}

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
}

void BM_MonteCarlo1000ToStartFlare(benchmark::State& state) {
  const auto spec =
      vtol::study::LoadStudySpec(std::string(VTOL_BENCH_DATA_DIR) + "/studies/mc1000.toml");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (auto _ : state) {
    long steps = 0;
    const double study_s = FlyStudy(spec, {}, steps);
    const double anchor_s = BareOdeSeconds(steps, cores);
    state.counters["study_s"] = study_s;
    state.counters["bare_ode_anchor_s"] = anchor_s;
    state.counters["ratio"] = study_s / anchor_s;
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["cores"] = cores;
  }
}
BENCHMARK(BM_MonteCarlo1000ToStartFlare)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

void BM_MonteCarlo10000ToTouchdown(benchmark::State& state) {
  auto spec = vtol::study::LoadStudySpec(std::string(VTOL_BENCH_DATA_DIR) + "/studies/mc1000.toml");
  spec.base = std::string(VTOL_BENCH_DATA_DIR) + "/scenes/landing.toml";
  spec.runs = 10000;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (auto _ : state) {
    long steps = 0;
    const double study_s = FlyStudy(spec, {}, steps);
    state.counters["study_s"] = study_s;
    state.counters["cases_per_s_per_core"] = 10000 / study_s / cores;
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["peak_rss_mb"] = PeakRssMb();
  }
}
BENCHMARK(BM_MonteCarlo10000ToTouchdown)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
