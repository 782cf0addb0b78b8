// Writes a scene back as TOML, fully resolved: every key the reader knows, defaults
// included, so that the file alone (with the same tables) flies the same run again.
#pragma once

#include <string>

#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::io {

// `model` is the one the scene flies (its vehicle with the scene's settings): its Table 2
// weights are written where the scene does not override them, and every number of its
// vehicle under [vehicle.GROUP], so that an edit of the vehicle file does not change the run.
std::string FormatResolvedScene(const sim::SceneDef& scene, const sim::SimModel& model);

}  // namespace vtol::io
