// The linearization of a flight at one operating point (vtolsim linearize): the bare
// airframe, the airframe with the FCS (guidance commands held), with the guidance too when
// the point is on the nominal, and the margins of the V_x and V_z loops; and the closed
// loops' modes at stations along the approach.
#pragma once

#include <optional>
#include <vector>

#include "analysis/linear_model.h"
#include "analysis/loop_margins.h"
#include "analysis/modes.h"
#include "analysis/operating_point.h"

namespace vtol::analysis {

// The band the loops are analysed over: below the slowest FCS mode, above the fastest.
inline constexpr double kMinFrequency_radps = 1e-3;
inline constexpr double kMaxFrequency_radps = 1e2;

struct LinearSystem {
  LinearModel model;
  std::vector<Mode> modes;
};

// A loop of the FCS broken at its control, the other loop closed, the guidance held.
struct LoopAnalysis {
  Control broken_at;  // the V_x loop at the longitudinal stick, the V_z loop at the collective
  LinearModel model;
  LoopMargins margins;
  FrequencyResponse response;
};

struct Linearization {
  OperatingPoint point;
  LinearSystem airframe;                      // controls held at trim; inputs (de, dc)
  LinearSystem fcs_loop;                      // airframe + FCS, eqs. (27)-(32)
  std::optional<LinearSystem> guidance_loop;  // + guidance, eqs. (16)-(17): on the nominal
  LoopAnalysis vx_loop, vz_loop;
};

// `scene` as StillAirScene gives it; `approach` the guidance it flies (sim::BuildGuidance).
Linearization LinearizeFlight(const sim::SimModel& model, const sim::SceneDef& scene,
                              const guidance::GuidanceModel& approach, const OperatingPoint& point);

struct Station {
  double x_m = 0;
  std::vector<Mode> fcs_loop, guidance_loop;
};

// The closed loops' modes on the nominal at `count` ranges spaced evenly from the approach's
// first range to its last (start-flare).
std::vector<Station> LinearizeAlongApproach(const sim::SimModel& model, const sim::SceneDef& scene,
                                            const guidance::GuidanceModel& approach, int count);

}  // namespace vtol::analysis
