#include "helpers.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "base/csv.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"

namespace vtol::test {

std::filesystem::path DataDir() {
  return VTOL_TEST_DATA_DIR;
}

std::string ScenePath(const std::string& file_name) {
  return (DataDir() / "scenes" / file_name).string();
}

const sim::SimModel& Model() {
  static const sim::SimModel model = io::LoadDefaultModel(DataDir());
  return model;
}

sim::SceneDef LoadSceneNamed(const std::string& file_name) {
  return io::LoadScene(DataDir() / "scenes" / file_name);
}

sim::SimModel ModelWithConstantCommand(double vx_mps, double vz_mps, double z_m) {
  sim::SimModel m = Model();
  m.schedule = guidance::GuidanceSchedule::FromPoints({{-3500, z_m, vx_mps, vz_mps, 0, 0}}, "test");
  return m;
}

CommandResult RunVtolsim(const std::string& args, const std::string& shell_prefix) {
  const std::string command = shell_prefix + VTOLSIM_EXE + " " + args + " 2>&1 </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed");
  CommandResult r;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("vtol-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string SceneErrorOf(const std::string& text, const std::vector<std::string>& settings) {
  return InputErrorOf([&] { io::ParseScene(text, "s.toml", settings); });
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<double> CsvColumn(const std::filesystem::path& csv, const std::string& name) {
  const base::CsvFile file = base::ReadCsv(csv, "CSV file", base::CsvRows::kMayBeNone);
  const auto column = file.FindColumn(name);
  if (!column) throw std::runtime_error(csv.string() + ": no column " + name);
  std::vector<double> values;
  for (const base::CsvRow& row : file.rows) {
    if (!row.fields[*column].empty()) values.push_back(base::ParseNumber(file, row, *column));
  }
  return values;
}

}  // namespace vtol::test
