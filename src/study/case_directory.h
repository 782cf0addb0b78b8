// One case of a study flown again with its full log: `sweep --case N`, and the worst cases a
// sweep keeps (`--keep-worst K --by COLUMN`), each a run directory that `vtolsim plot` and
// `vtolsim render` read like any other.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "base/column_table.h"
#include "sim/model.h"
#include "study/study_inputs.h"
#include "study/study_record.h"

namespace vtol::study {

// Flies case i and writes dir/log.csv, summary.json, scene.toml (the case's resolved scene)
// and schedule.csv, as `vtolsim run` does, and dir/case.csv: cases.csv's header and the
// case's row, the same bytes; returns that row. summary.json's command is the one that flies
// it again. Throws InputError when the case is invalid (its values refused by the scene
// reader).
std::string WriteCaseDirectory(const std::filesystem::path& dir, const sim::SimModel& model,
                               const std::filesystem::path& data_dir, const StudyInputs& study,
                               const std::string& spec_name, std::uint64_t case_index);

// Throws InputError unless `column` is a numeric output column of cases.csv.
void CheckWorstColumn(const std::string& column);

// The worst `policy.count` cases of cases.csv by |column|, largest first (ties: lower case
// first). Cases that failed before they had the figure (no touchdown, say) come before all
// of them; cases not flown ("invalid", "error") and successful cases without it are never chosen.
std::vector<std::uint64_t> WorstCases(const base::ColumnTable& cases, const WorstPolicy& policy);

// Writes dir/worst/worst.csv (rank, case, status, the column) and dir/worst/case-NNNN/ for
// each of `worst` (WriteCaseDirectory).
void WriteWorstCases(const std::filesystem::path& dir, const sim::SimModel& model,
                     const std::filesystem::path& data_dir, const StudyInputs& study,
                     const std::string& spec_name, const base::ColumnTable& cases,
                     const WorstPolicy& policy);

// "case-0417": the directory name of a kept case (at least four digits).
std::string CaseDirectoryName(std::uint64_t case_index);

}  // namespace vtol::study
