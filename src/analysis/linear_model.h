// The linear model of a flight about an operating point: the Jacobians of the simulation's
// own rates (sim::ComputeFlightRates) by central differences. Some controls may be flown in
// place of the FCS's (the loops broken there): they are the model's inputs, and the FCS's
// values of them its outputs. docs/MODEL.md ("Linearization") gives the choices.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "analysis/flight_variables.h"
#include "analysis/operating_point.h"

namespace vtol::analysis {

struct LinearModel {
  std::vector<StateVar> states;  // the others are held at the operating point
  std::vector<Control> inputs;   // flown in place of the FCS's
  Eigen::MatrixXd a;             // d(d states/dt) / d states
  Eigen::MatrixXd b;             // d(d states/dt) / d inputs
  Eigen::MatrixXd c;             // d(the FCS's value of each input) / d states
  Eigen::MatrixXd d;             // d(the FCS's value of each input) / d inputs
};

// The bare airframe: the rigid body with both controls held, inputs (de, dc).
inline const std::vector<StateVar> kAirframeStates{StateVar::kVx, StateVar::kVz, StateVar::kTheta,
                                                   StateVar::kQ};
// The airframe with the FCS, eqs. (27)-(32); z enters through the collective's K_Z term.
inline const std::vector<StateVar> kFcsLoopStates{
    StateVar::kZ, StateVar::kVx,       StateVar::kVz,          StateVar::kTheta,
    StateVar::kQ, StateVar::kVxErrInt, StateVar::kThetaErrInt, StateVar::kVzcInt};
// With the guidance too (eqs. 16-17), which is indexed by range: every state.
inline const std::vector<StateVar> kGuidanceLoopStates{
    StateVar::kX, StateVar::kZ,        StateVar::kVx,          StateVar::kVz,    StateVar::kTheta,
    StateVar::kQ, StateVar::kVxErrInt, StateVar::kThetaErrInt, StateVar::kVzcInt};

// The relative size of the central differences' steps: each variable v is moved by
// kRelativeStep (1 + |v|) either way (docs/MODEL.md).
inline constexpr double kRelativeStep = 1e-6;

LinearModel Linearize(const Flight& flight, const OperatingPoint& point,
                      const std::vector<StateVar>& states, const std::vector<Control>& inputs);

}  // namespace vtol::analysis
