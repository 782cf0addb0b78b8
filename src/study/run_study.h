// Flies a study's cases and writes one row per case to cases.csv as they finish, in case
// order: memory stays that of a few runs at a time, however many cases there are.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sim/model.h"
#include "study/spec.h"

namespace vtol::study {

struct StudyCounts {
  std::uint64_t cases = 0;
  std::map<std::string, std::uint64_t> by_status;  // "reached-stop", "crashed", "invalid", ...
  std::vector<std::string> refusals;               // why the first few "invalid" cases were refused
};

// `settings` (--set) apply to the base scene before each case's own values. A case whose
// values the scene reader refuses (a draw outside a key's range) is a row with status
// "invalid", never the end of the study; a base scene that is bad by itself (or with
// `settings`) throws InputError before any case is flown. `progress(done, total)` is called after
// each batch.
StudyCounts RunStudy(const sim::SimModel& model, const StudySpec& spec,
                     const std::vector<std::string>& settings,
                     const std::filesystem::path& cases_csv, int jobs,
                     const std::function<void(std::uint64_t, std::uint64_t)>& progress);

// cases.csv's columns: case, each grid and varied key as the spec names it, status, then the
// outputs named as summary.json's keys joined by dots.
std::vector<std::string> CasesCsvColumns(const StudySpec& spec);

}  // namespace vtol::study
