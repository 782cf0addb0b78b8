// The limits a run flew against, as its time histories draw them: the vehicle's control
// travel (TR-64 Table B-I: collective 0 to 12.8 in, longitudinal stick +-5.5 in) and the
// bounds of the guidance's velocity commands. A run directory's scene.toml is the fully
// resolved scene, so its [vehicle.controls] and [vehicle.commands] are the numbers flown,
// a scene's own [vehicle.GROUP] settings included.
#pragma once

#include <filesystem>
#include <optional>

#include "plot/figure.h"

namespace vtol::plot {

struct RunLimits {
  std::optional<Range> collective_cm, longitudinal_cm;  // Range: {min, max}
  std::optional<Range> vxc_mps, vzc_mps;
};

// Reads [vehicle.controls] collective_min_cm ... and [vehicle.commands] vxc_min_mps ...
// from a run's scene.toml; a limit whose keys are absent (a scene.toml of an older vtolsim)
// is left empty and drawn without a band. Throws InputError naming the file on malformed
// TOML or a non-numeric limit.
RunLimits ReadRunLimits(const std::filesystem::path& scene_toml);

}  // namespace vtol::plot
