#include "sim/guidance_setup.h"

#include <cmath>

#include "base/input_error.h"

namespace vtol::sim {

guidance::SynthesisWeights SceneWeights(const SimModel& model, const SceneDef& scene) {
  guidance::SynthesisWeights w = model.weights;
  const auto& g = scene.guidance;
  if (g.dz_f_m) w.dz_f_m = *g.dz_f_m;
  if (g.dz_0_m) w.dz_0_m = *g.dz_0_m;
  if (g.dvxc_0_mps) w.dvxc_0_mps = *g.dvxc_0_mps;
  if (g.dvzc_0_mps) w.dvzc_0_mps = *g.dvzc_0_mps;
  return w;
}

std::vector<guidance::RangeGainSample> SynthesizeApproachGains(
    const guidance::NominalTrajectory& nominal, const guidance::SynthesisWeights& weights) {
  const double x_flare_m = nominal.phases()[nominal.PhaseIndex("flare")].x0_m;
  return guidance::SynthesizeRangeGains(nominal, weights, nominal.params().start_x_m, x_flare_m,
                                        kSynthesisStep_m);
}

guidance::VelocityLoop VelocityLoopX(const SimModel& model, const SceneDef& scene) {
  // The point masses are flown as the guidance was designed on them (eqs. 1-3).
  if (scene.sim.model != plant::PlantModel::kRigid) return {};
  return {1 / (model.aero_constants.gravity_mps2 * std::abs(model.gains.k_vx_rad_s_per_m)),
          model.gains.k_ivx_per_s};
}

guidance::GuidanceModel BuildGuidance(const SimModel& model, const SceneDef& scene) {
  const bool synthesized = scene.guidance.schedule == SceneDef::Guidance::Schedule::kSynthesized;
  const bool to_touchdown = scene.sim.stop == SceneDef::Sim::Stop::kTouchdown;
  if (!synthesized && !model.has_stored_guidance) {
    throw InputError("vehicle " + model.vehicle_name +
                     " has no stored guidance (Table 3, its file's tables.stored_guidance): "
                     "fly the synthesized schedule, guidance.schedule = \"synthesized\"");
  }
  const guidance::NominalTrajectory nominal(scene.nominal);
  guidance::GuidanceModel g{model.schedule, std::nullopt, nominal};
  if (!synthesized && !to_touchdown) return g;

  if (synthesized) {
    g.approach = guidance::MakeSynthesizedSchedule(
        nominal, SynthesizeApproachGains(nominal, SceneWeights(model, scene)));
  }
  if (to_touchdown) {
    g.terminal =
        guidance::MakeTerminalGuidance(nominal, g.approach.last_x_m(), scene.guidance.terminal_x,
                                       scene.guidance.terminal_z, VelocityLoopX(model, scene));
  }
  return g;
}

}  // namespace vtol::sim
