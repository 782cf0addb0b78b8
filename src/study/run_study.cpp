#include "study/run_study.h"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "sim/batch.h"
#include "study/case_outputs.h"
#include "study/study_results.h"

namespace vtol::study {

StudyCounts RunStudy(const sim::SimModel& model, const StudyInputs& study, const Shard& shard,
                     const std::filesystem::path& dir, int jobs,
                     const std::function<void(std::uint64_t, const StudyCounts&)>& progress) {
  const std::uint64_t all = CaseCount(study.spec);
  StudyCounts counts;
  counts.cases = shard.CasesIn(all);
  base::CheckedFile cases(dir / "cases.csv");
  base::CheckedFile stations(dir / "stations.csv");
  cases.Write(fmt::format("{}\n", fmt::join(CasesCsvColumns(study.spec), ",")));
  stations.Write(fmt::format("{}\n", fmt::join(StationsCsvColumns(study.stations_m), ",")));
  // A few cases per worker at a time: enough to keep the cores busy, few enough that the
  // results held in memory stay bounded.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::uint64_t batch = 4 * static_cast<std::uint64_t>(jobs > 0 ? jobs : cores);
  std::uint64_t done = 0;
  for (std::uint64_t first = shard.index - 1; first < all; first += batch * shard.count) {
    std::vector<std::uint64_t> ids;
    for (std::uint64_t i = first; i < all && ids.size() < batch; i += shard.count) {
      ids.push_back(i);
    }
    // A case the scene reader refuses, or whose run throws, is a row all the same: its
    // status says why it was not flown ("invalid", "error"), empty while it may be.
    std::vector<std::vector<CaseValue>> values;
    std::vector<std::string> not_flown(ids.size());
    std::vector<sim::SceneDef> scenes;
    const auto note = [&](std::uint64_t i, const std::string& why) {
      if (counts.refusals.size() < 5) counts.refusals.push_back(fmt::format("case {}: {}", i, why));
    };
    for (std::size_t k = 0; k < ids.size(); ++k) {
      values.push_back(CaseValues(study.spec, ids[k]));
      try {
        scenes.push_back(CaseScene(study, values.back()));
      } catch (const InputError& e) {
        not_flown[k] = "invalid";
        note(ids[k], e.what());
      }
    }
    const std::vector<sim::TriedRun> runs =
        sim::TryRunScenes(model, scenes, jobs, sim::WithoutLog(study.stations_m));
    std::string case_rows, station_rows;
    std::size_t flown = 0;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const sim::TriedRun* run = not_flown[k].empty() ? &runs[flown++] : nullptr;
      if (run && !run->result) {
        not_flown[k] = run->bad_input ? "invalid" : "error";
        note(ids[k], run->error);
      }
      const sim::RunResult* r = not_flown[k].empty() ? &*run->result : nullptr;
      const std::string status = r ? sim::ToString(r->status) : not_flown[k];
      ++counts.by_status[status];
      if (!r || !sim::Succeeded(r->status)) ++counts.failed;
      case_rows += CaseRow(ids[k], values[k], status, r);
      station_rows += StationsRow(ids[k], study.stations_m, r);
    }
    cases.Write(case_rows);
    stations.Write(station_rows);
    done += ids.size();
    if (progress) progress(done, counts);
  }
  cases.Close();
  stations.Close();
  return counts;
}

StudyRecord DescribeStudy(const StudyInputs& study, const std::filesystem::path& data_dir,
                          const std::filesystem::path& spec_path,
                          const std::vector<std::string>& settings) {
  StudyRecord record = ThisBuild(study.model, data_dir);
  record.spec_name = spec_path.filename().string();
  record.settings = settings;
  record.cases = CaseCount(study.spec);
  return record;
}

StudyCounts WriteStudy(const StudyInputs& study, const StudyRecord& record,
                       const std::filesystem::path& spec_path,
                       const std::filesystem::path& data_dir, const std::filesystem::path& dir,
                       int jobs,
                       const std::function<void(std::uint64_t, const StudyCounts&)>& progress) {
  WriteStudyDescription(dir, base::ReadWholeFile(spec_path, "study spec"), study.base_text, record);
  const StudyCounts counts =
      RunStudy(study.model, study, record.shard.value_or(Shard{}), dir, jobs, progress);
  if (!record.shard) WriteStudyResults(dir, study.model, data_dir, study, record);
  return counts;
}

}  // namespace vtol::study
