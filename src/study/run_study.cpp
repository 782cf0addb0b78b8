#include "study/run_study.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <thread>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "io/scene_file.h"
#include "sim/batch.h"

namespace vtol::study {
namespace {

// The outputs of a case, after its key values and status.
const std::vector<std::string>& OutputColumns() {
  static const std::vector<std::string> columns = {"terminal.dh_m",
                                                   "terminal.dvx_mps",
                                                   "terminal.dvz_mps",
                                                   "touchdown.x_m",
                                                   "touchdown.vz_mps",
                                                   "touchdown.vx_mps",
                                                   "touchdown.theta_deg",
                                                   "touchdown.peak_gear_load_N",
                                                   "touchdown.outcome",
                                                   "limits.collective_min_s",
                                                   "limits.collective_max_s",
                                                   "limits.longitudinal_min_s",
                                                   "limits.longitudinal_max_s",
                                                   "fuel_burned_kg",
                                                   "steps"};
  return columns;
}

// An empty field where the case has no such output (no terminal state, no touchdown).
std::string Row(std::uint64_t case_index, const std::vector<CaseValue>& values,
                const std::string& status, const sim::RunResult* r) {
  std::string row = fmt::format("{}", case_index);
  for (const CaseValue& v : values) row += fmt::format(",{}", v.value);
  row += "," + status;
  if (r && r->passed_stop_x) {
    const auto& e = r->terminal.errors;
    row += fmt::format(",{},{},{}", e.dh_m, e.dvx_mps, e.dvz_mps);
  } else {
    row += ",,,";
  }
  if (r && r->touchdown) {
    const auto& t = *r->touchdown;
    row += fmt::format(",{},{},{},{},{},{}", t.x_m, t.vz_mps, t.vx_mps, t.theta_deg,
                       t.peak_gear_load_N, sim::ToString(t.outcome));
  } else {
    row += ",,,,,,";
  }
  if (r) {
    const auto& l = r->limits;
    row += fmt::format(",{},{},{},{},{},{}", l.collective_min_s, l.collective_max_s,
                       l.longitudinal_min_s, l.longitudinal_max_s, r->fuel_burned_kg, r->steps);
  } else {
    row += ",,,,,,";
  }
  return row + "\n";
}

}  // namespace

std::vector<std::string> CasesCsvColumns(const StudySpec& spec) {
  std::vector<std::string> columns = {"case"};
  for (const GridKey& g : spec.grid) columns.push_back(g.key);
  for (const VariedKey& v : spec.vary) columns.push_back(v.key);
  columns.push_back("status");
  for (const std::string& c : OutputColumns()) columns.push_back(c);
  return columns;
}

StudyCounts RunStudy(const sim::SimModel& model, const StudySpec& spec,
                     const std::vector<std::string>& settings,
                     const std::filesystem::path& cases_csv, int jobs,
                     const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  // The base scene read once, and checked with the user's settings before any case: a bad
  // base is the study's error, not every case's.
  const std::string base_text = base::ReadWholeFile(spec.base, "base scene");
  (void)io::ParseScene(base_text, spec.base, settings);
  StudyCounts counts;
  counts.cases = CaseCount(spec);
  base::CheckedFile out(cases_csv);
  out.Write(fmt::format("{}\n", fmt::join(CasesCsvColumns(spec), ",")));
  // A few cases per worker at a time: enough to keep the cores busy, few enough that the
  // logs held in memory (a few MB each) stay bounded.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::uint64_t batch = 4 * static_cast<std::uint64_t>(jobs > 0 ? jobs : cores);
  for (std::uint64_t first = 0; first < counts.cases; first += batch) {
    const std::uint64_t last = std::min(counts.cases, first + batch);
    std::vector<std::vector<CaseValue>> values;
    std::vector<std::optional<std::string>> refused;
    std::vector<sim::SceneDef> scenes;
    for (std::uint64_t i = first; i < last; ++i) {
      values.push_back(CaseValues(spec, i));
      std::vector<std::string> all = settings;
      for (const std::string& s : CaseSettings(values.back())) all.push_back(s);
      try {
        scenes.push_back(io::ParseScene(base_text, spec.base, all));
        refused.emplace_back();
      } catch (const InputError& e) {
        refused.emplace_back(e.what());
        if (counts.refusals.size() < 5) {
          counts.refusals.push_back(fmt::format("case {}: {}", i, e.what()));
        }
      }
    }
    const std::vector<sim::RunResult> results = sim::RunScenes(model, scenes, jobs);
    std::string rows;
    std::size_t flown = 0;
    for (std::uint64_t i = first; i < last; ++i) {
      const std::size_t k = i - first;
      const sim::RunResult* r = refused[k] ? nullptr : &results[flown++];
      const std::string status = r ? sim::ToString(r->status) : "invalid";
      ++counts.by_status[status];
      rows += Row(i, values[k], status, r);
    }
    out.Write(rows);
    if (progress) progress(last, counts.cases);
  }
  out.Close();
  return counts;
}

}  // namespace vtol::study
