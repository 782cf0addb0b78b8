// What `vtolsim run` spends writing a run directory, for the nominal (11,600 rows, 3.9 MB
// of log.csv): formatting the log alone, the whole run directory, and how much of a file's
// write is its fsync.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/checked_file.h"
#include "io/provenance.h"
#include "io/run_outputs.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "sim/run.h"

namespace {

namespace fs = std::filesystem;

struct NominalRun {
  vtol::sim::SimModel model = vtol::io::LoadDefaultModel(VTOL_BENCH_DATA_DIR);
  vtol::sim::SceneDef scene =
      vtol::io::LoadScene(std::string(VTOL_BENCH_DATA_DIR) + "/scenes/run10-nominal.toml");
  vtol::sim::RunResult result = vtol::sim::RunScene(model, scene);
};

const NominalRun& Nominal() {
  static const NominalRun run;
  return run;
}

fs::path ScratchDir() {
  const fs::path dir =
      fs::temp_directory_path() / ("vtol_bench_outputs." + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

// log.csv's bytes, as io::WriteLogCsv writes them.
std::string LogBytes() {
  const fs::path dir = ScratchDir();
  vtol::io::WriteLogCsv(dir / "log.csv", Nominal().result.log, 1);
  std::ifstream in(dir / "log.csv", std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  fs::remove_all(dir);
  return bytes.str();
}

// log.csv formatted and written, fsync included.
void BM_WriteLogCsv(benchmark::State& state) {
  Nominal();
  const fs::path dir = ScratchDir();
  for (auto _ : state) vtol::io::WriteLogCsv(dir / "log.csv", Nominal().result.log, 1);
  state.counters["MB"] = static_cast<double>(fs::file_size(dir / "log.csv")) / 1e6;
  fs::remove_all(dir);
}
BENCHMARK(BM_WriteLogCsv)->Unit(benchmark::kMillisecond);

// The four files of the run directory, as `vtolsim run --no-plots` writes them.
void BM_WriteRunFiles(benchmark::State& state) {
  const NominalRun& run = Nominal();
  const fs::path dir = ScratchDir();
  const vtol::io::Provenance provenance{};
  for (auto _ : state) {
    vtol::io::WriteRunFiles(dir, run.model, run.scene, run.result, 1, provenance);
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_WriteRunFiles)->Unit(benchmark::kMillisecond);

// log.csv's bytes written by base::WriteWholeFile (write, fsync, close) ...
void BM_WriteWholeFileLog(benchmark::State& state) {
  const std::string bytes = LogBytes();
  const fs::path dir = ScratchDir();
  for (auto _ : state) vtol::base::WriteWholeFile(dir / "log.csv", bytes);
  fs::remove_all(dir);
}
BENCHMARK(BM_WriteWholeFileLog)->Unit(benchmark::kMillisecond);

// ... and the same without the fsync: the difference is the fsync's share.
void BM_WriteLogWithoutFsync(benchmark::State& state) {
  const std::string bytes = LogBytes();
  const fs::path dir = ScratchDir();
  for (auto _ : state) {
    const int fd =
        ::open((dir / "log.csv").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    std::string_view rest = bytes;
    while (!rest.empty()) {
      const ssize_t n = ::write(fd, rest.data(), rest.size());
      if (n <= 0) break;
      rest.remove_prefix(static_cast<std::size_t>(n));
    }
    ::close(fd);
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_WriteLogWithoutFsync)->Unit(benchmark::kMillisecond);

}  // namespace
