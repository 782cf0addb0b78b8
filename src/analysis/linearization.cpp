#include "analysis/linearization.h"

namespace vtol::analysis {
namespace {

constexpr int kResponsePoints = 400;

LinearSystem Analyse(const Flight& flight, const OperatingPoint& point,
                     const std::vector<StateVar>& states, const std::vector<Control>& inputs = {}) {
  LinearSystem s{Linearize(flight, point, states, inputs), {}};
  s.modes = ComputeModes(s.model);
  return s;
}

LoopAnalysis BreakLoop(const Flight& flight, const OperatingPoint& point, Control at) {
  LoopAnalysis loop{at, Linearize(flight, point, kFcsLoopStates, {at}), {}, {}};
  loop.margins = ComputeMargins(loop.model, kMinFrequency_radps, kMaxFrequency_radps);
  loop.response = ComputeFrequencyResponse(loop.model, kMinFrequency_radps, kMaxFrequency_radps,
                                           kResponsePoints);
  return loop;
}

}  // namespace

Linearization LinearizeFlight(const sim::SimModel& model, const sim::SceneDef& scene,
                              const guidance::GuidanceModel& approach,
                              const OperatingPoint& point) {
  const guidance::GuidanceModel held = HeldCommands(point);
  const Flight flight{model, scene, held};
  Linearization lin{point,
                    Analyse(flight, point, kAirframeStates, {Control::kDe, Control::kDc}),
                    Analyse(flight, point, kFcsLoopStates),
                    std::nullopt,
                    BreakLoop(flight, point, Control::kDe),
                    BreakLoop(flight, point, Control::kDc)};
  if (point.nominal_x_m) {
    lin.guidance_loop = Analyse({model, scene, approach}, point, kGuidanceLoopStates);
  }
  return lin;
}

std::vector<Station> LinearizeAlongApproach(const sim::SimModel& model, const sim::SceneDef& scene,
                                            const guidance::GuidanceModel& approach, int count) {
  std::vector<Station> stations;
  const double x0 = approach.approach.first_x_m(), x1 = approach.approach.last_x_m();
  for (int i = 0; i < count; ++i) {
    const double x = x0 + (x1 - x0) * i / std::max(1, count - 1);
    const OperatingPoint point = NominalAt(model, approach, x);
    const guidance::GuidanceModel held = HeldCommands(point);
    stations.push_back({x, Analyse({model, scene, held}, point, kFcsLoopStates).modes,
                        Analyse({model, scene, approach}, point, kGuidanceLoopStates).modes});
  }
  return stations;
}

}  // namespace vtol::analysis
