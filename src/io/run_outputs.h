// What `vtolsim run` writes: log.csv (the time series, columns named with units) and
// summary.json, into a directory that appears whole or not at all.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>

#include "sim/run.h"
#include "sim/scene.h"

namespace vtol::io {

// The log's columns, in order; names carry units (DESIGN.md: units in every name).
const std::vector<std::string>& LogColumns();

// Every `every`-th row, plus the last; numbers printed with round-trip precision so that
// the same run gives the same bytes.
void WriteLogCsv(std::ostream& out, const std::vector<sim::LogRow>& log, int every);

nlohmann::json MakeSummary(const sim::SceneDef& scene, const sim::RunResult& result);

// Writes log.csv and summary.json into a temporary sibling of `dir` and renames it into
// place (replacing an earlier run's directory); on any failure nothing is left behind.
void WriteRunDirectory(const std::filesystem::path& dir, const sim::SceneDef& scene,
                       const sim::RunResult& result, int log_every);

// Creates a temporary sibling of `dir`, lets `fill` write into it, and renames it into
// place (replacing an earlier `dir`); if `fill` throws, nothing is left behind.
void WriteDirectoryAtomically(const std::filesystem::path& dir,
                              const std::function<void(const std::filesystem::path& tmp)>& fill);

// Writes `text` to `path` through a temporary file and a rename.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace vtol::io
