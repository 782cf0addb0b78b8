// What `vtolsim run` writes: log.csv (the time series, columns named with units) and
// summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "sim/run.h"
#include "sim/scene.h"

namespace vtol::io {

// The log's columns, in order; names carry units (docs/ARCHITECTURE.md: units in every name).
const std::vector<std::string>& LogColumns();

// Every `every`-th row, plus the last; numbers printed with round-trip precision so that
// the same run gives the same bytes.
void WriteLogCsv(std::ostream& out, const std::vector<sim::LogRow>& log, int every);

nlohmann::json MakeSummary(const sim::SceneDef& scene, const sim::RunResult& result);

// Writes dir/log.csv and dir/summary.json (creating dir): into an output set's staging
// directory (base/output_set.h), which puts them in place. Every write is checked; throws
// base::OutputFailed.
void WriteRunFiles(const std::filesystem::path& dir, const sim::SceneDef& scene,
                   const sim::RunResult& result, int log_every);

}  // namespace vtol::io
