// A study's statistics, from its cases.csv and stations.csv alone (so that a merge of
// shards and the sweep that flew them all write the same bytes): stats.json and
// envelope.csv.
#pragma once

#include <filesystem>

#include "base/column_table.h"
#include "study/study_inputs.h"

namespace vtol::study {

// cases.csv read back: its text columns are status and touchdown.outcome.
base::ColumnTable ReadCases(const std::filesystem::path& cases_csv);

// dir/stats.json: the number of cases, the counts by status and by touchdown outcome, one
// object per numeric column of cases.csv (n, mean, sd, min, max, mean -+ 3 sd, percentiles),
// and the touchdown point's CEP50 and CEP95 about the aim point x = 0.
void WriteStudyStats(const std::filesystem::path& dir, const base::ColumnTable& cases);

// dir/envelope.csv: a row per range station, the base's nominal there, and for each of
// h - h_n, V_x - V_xn, V_z - V_zn the n, mean, sd, min, percentiles and max over the cases.
void WriteEnvelope(const std::filesystem::path& dir, const StudyInputs& study);

}  // namespace vtol::study
