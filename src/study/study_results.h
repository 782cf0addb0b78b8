// What a whole study writes after its rows, from the rows alone: the same for a sweep and for
// a merge of its shards.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sim/model.h"
#include "study/study_inputs.h"
#include "study/study_record.h"

namespace vtol::study {

// Reads dir/cases.csv and dir/stations.csv and writes dir/stats.json, dir/envelope.csv and,
// with a policy, dir/worst/ (the worst cases flown again with their logs).
void WriteStudyResults(const std::filesystem::path& dir, const sim::SimModel& model,
                       const std::filesystem::path& data_dir, const StudyInputs& study,
                       const StudyRecord& record);

}  // namespace vtol::study
