// Flies a study's cases (or one shard's) and writes a row per case to cases.csv and
// stations.csv as they finish, in case order: memory stays that of a few runs at a time,
// however many cases there are.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sim/model.h"
#include "study/study_inputs.h"
#include "study/study_record.h"

namespace vtol::study {

struct StudyCounts {
  std::uint64_t cases = 0;   // flown or refused, in this shard
  std::uint64_t failed = 0;  // neither reached-stop nor landed (invalid ones included)
  // "reached-stop", "crashed", ..., "invalid" (values refused by the scene reader or the
  // guidance: not flown), "error" (the run threw)
  std::map<std::string, std::uint64_t> by_status;
  std::vector<std::string> refusals;  // why the first few invalid or error cases were not flown
};

// Writes dir/cases.csv and dir/stations.csv (case_outputs.h) for the cases of `shard` (a whole
// study: Shard{}, 1/1). A case that cannot be flown is a row with status "invalid" or "error",
// never the end of the study. `progress(done, counts)` is called after each batch.
StudyCounts RunStudy(const sim::SimModel& model, const StudyInputs& study, const Shard& shard,
                     const std::filesystem::path& dir, int jobs,
                     const std::function<void(std::uint64_t, const StudyCounts&)>& progress);

// A study's record as `vtolsim sweep` and vtolsim.sweep make it: this build's (ThisBuild),
// the spec's file name, the settings and the whole study's case count. The caller adds a
// shard or a worst-case policy.
StudyRecord DescribeStudy(const StudyInputs& study, const std::filesystem::path& data_dir,
                          const std::filesystem::path& spec_path,
                          const std::vector<std::string>& settings);

// A study written into `dir` (an output set's staging directory) as `vtolsim sweep` and
// vtolsim.sweep write it: its description (WriteStudyDescription, the spec's text read from
// spec_path again), its cases (RunStudy, of record.shard or of the whole study) and, for a
// whole study, its results (study/study_results.h).
StudyCounts WriteStudy(const StudyInputs& study, const StudyRecord& record,
                       const std::filesystem::path& spec_path,
                       const std::filesystem::path& data_dir, const std::filesystem::path& dir,
                       int jobs,
                       const std::function<void(std::uint64_t, const StudyCounts&)>& progress);

}  // namespace vtol::study
