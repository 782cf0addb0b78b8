// Runs many scenes in parallel, one per worker thread; each run is itself sequential and
// deterministic, so the results do not depend on the number of workers.
#pragma once

#include <vector>

#include "sim/run.h"

namespace vtol::sim {

// results[i] is RunScene(model, scenes[i], options); `jobs` <= 0 means one worker per core.
std::vector<RunResult> RunScenes(const SimModel& model, const std::vector<SceneDef>& scenes,
                                 int jobs, const RunOptions& options = {});

}  // namespace vtol::sim
