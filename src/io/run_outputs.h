// What `vtolsim run` writes: log.csv (the time series, columns named with units),
// summary.json (how the run ended, and its provenance), scene.toml and schedule.csv.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "io/provenance.h"
#include "sim/model.h"
#include "sim/run.h"
#include "sim/scene.h"

namespace vtol::io {

// Writes log.csv to `path` (base::CheckedFile): the header (base/log_schema.h's columns),
// then every `every`-th row plus the last; numbers printed with round-trip precision so
// that the same run gives the same bytes.
void WriteLogCsv(const std::filesystem::path& path, const std::vector<sim::LogRow>& log, int every);

nlohmann::json MakeSummary(const sim::SceneDef& scene, const sim::RunResult& result);

// The files of a run directory, in order: log.csv, summary.json (with the provenance),
// scene.toml (the resolved scene, Table 2's weights from `model` where the scene sets
// none), schedule.csv (result.schedule), so that the run can be flown again and re-plotted
// from its own files.
const std::vector<std::string>& RunFileNames();

// Writes them into dir (creating it): an output set's staging directory
// (base/output_set.h), which puts them in place. Every write is checked; throws
// base::OutputFailed.
void WriteRunFiles(const std::filesystem::path& dir, const sim::SimModel& model,
                   const sim::SceneDef& scene, const sim::RunResult& result, int log_every,
                   const Provenance& provenance);

}  // namespace vtol::io
