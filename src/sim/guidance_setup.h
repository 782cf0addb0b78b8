// The guidance a scene flies, built once per run from the model's tables and the scene's
// settings: Table 3 or the synthesized schedule for the approach, and the time-indexed
// terminal law when the scene flies on to touchdown.
#pragma once

#include "guidance/guidance_law.h"
#include "sim/model.h"
#include "sim/scene.h"

namespace vtol::sim {

// Range spacing of the synthesized schedule and of its Riccati integration.
inline constexpr double kSynthesisStep_m = 1.0;

// Table 2's weights with the scene's overrides.
guidance::SynthesisWeights SceneWeights(const SimModel& model, const SceneDef& scene);

// Eq. (14) on the nominal's approach, from its start to the start of its flare (the
// report's x_i = -3500 m, x_f = -600 m), sampled every kSynthesisStep_m.
std::vector<guidance::RangeGainSample> SynthesizeApproachGains(
    const guidance::NominalTrajectory& nominal, const guidance::SynthesisWeights& weights);

// The loop that flies V_xc, as the terminal law leads it (guidance::VelocityLoop): the rigid
// body's FCS of eq. (30); none for the point masses.
guidance::VelocityLoop VelocityLoopX(const SimModel& model, const SceneDef& scene);

// Throws InputError if the scene's nominal parameters admit no path.
guidance::GuidanceModel BuildGuidance(const SimModel& model, const SceneDef& scene);

}  // namespace vtol::sim
