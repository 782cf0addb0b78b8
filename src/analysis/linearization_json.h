// linearization.json (docs/LINEARIZE.md): the operating point, each linear model's matrices
// with its state and input names and units, the modes, the loops' margins, the stations.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/linearization.h"

namespace vtol::analysis {

nlohmann::json LinearizationJson(const Linearization& lin, const std::vector<Station>& stations);

}  // namespace vtol::analysis
