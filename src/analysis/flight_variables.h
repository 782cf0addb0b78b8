// The variables of a linearized flight: the simulation's own continuous state (the rigid
// body's kinematics in the report's frame and the FCS integrators of eqs. 27-29) and the two
// controls, named as the log's columns and SimState's fields are.
#pragma once

#include <array>
#include <string>

#include "fcs/control_law.h"
#include "plant/kinematics.h"

namespace vtol::analysis {

enum class StateVar { kX, kZ, kVx, kVz, kTheta, kQ, kVxErrInt, kThetaErrInt, kVzcInt };
inline constexpr std::size_t kStateVarCount = 9;

enum class Control { kDe, kDc };  // longitudinal stick, collective stick

struct VariableInfo {
  const char* name;    // as the field is named: "vx_mps"
  const char* unit;    // "m/s"
  const char* symbol;  // the report's symbol, for tables and plots: "V_x"
};

const VariableInfo& Info(StateVar v);
const VariableInfo& Info(Control c);

// Every state variable, indexed by StateVar.
using FullState = std::array<double, kStateVarCount>;

FullState Pack(const plant::Kinematics& kin, const fcs::FcsState& fcs);
void Unpack(const FullState& s, plant::Kinematics& kin, fcs::FcsState& fcs);

inline double& At(FullState& s, StateVar v) {
  return s[static_cast<std::size_t>(v)];
}
inline double At(const FullState& s, StateVar v) {
  return s[static_cast<std::size_t>(v)];
}

}  // namespace vtol::analysis
