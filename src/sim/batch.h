// Runs many scenes in parallel, one per worker thread; each run is itself sequential and
// deterministic, so the results do not depend on the number of workers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/run.h"

namespace vtol::sim {

// results[i] is RunScene(model, scenes[i], options); `jobs` <= 0 means one worker per core.
// The first exception of any run is rethrown once all workers have stopped.
std::vector<RunResult> RunScenes(const SimModel& model, const std::vector<SceneDef>& scenes,
                                 int jobs, const RunOptions& options = {});
// The same, scenes[i] flown with *models[i] (scenes of different vehicles in one batch).
std::vector<RunResult> RunScenes(const std::vector<const SimModel*>& models,
                                 const std::vector<SceneDef>& scenes, int jobs,
                                 const RunOptions& options = {});

// One run of TryRunScenes: its result, or why it could not be flown.
struct TriedRun {
  std::optional<RunResult> result;
  bool bad_input = false;  // the error was an InputError (e.g. a nominal with no path)
  std::string error;
};

// As RunScenes, but a run that throws is that run's error, not the batch's: a study's case
// is a row whatever happens to it.
std::vector<TriedRun> TryRunScenes(const SimModel& model, const std::vector<SceneDef>& scenes,
                                   int jobs, const RunOptions& options = {});

}  // namespace vtol::sim
