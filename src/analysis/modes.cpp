#include "analysis/modes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace vtol::analysis {
namespace {

// Below this |eigenvalue| [1/s] a mode is neutral: a variable the rest does not feed back on
// (the range; the altitude datum, z and V_zcI moved together), not a motion with a time
// constant.
constexpr double kNeutral_per_s = 1e-7;

// A second motion with at least this share of a mode is named beside the first.
constexpr double kSecondShare = 0.25;

// The rigid body's motions, then the FCS integrators (ModeName relies on the order).
enum class Motion {
  kRange,
  kHeave,
  kSpeed,
  kPitch,
  kVxIntegral,
  kPitchIntegral,
  kAltitudeIntegral
};

const char* Name(Motion m) {
  switch (m) {
    case Motion::kRange:
      return "range";
    case Motion::kHeave:
      return "heave";
    case Motion::kSpeed:
      return "speed";
    case Motion::kPitch:
      return "pitch";
    case Motion::kVxIntegral:
      return "V_x integrator";
    case Motion::kPitchIntegral:
      return "pitch integrator";
    case Motion::kAltitudeIntegral:
      return "altitude (V_zcI)";
  }
  return "";
}

Motion MotionOf(StateVar v) {
  switch (v) {
    case StateVar::kX:
      return Motion::kRange;
    case StateVar::kZ:
    case StateVar::kVz:
      return Motion::kHeave;
    case StateVar::kVx:
      return Motion::kSpeed;
    case StateVar::kTheta:
    case StateVar::kQ:
      return Motion::kPitch;
    case StateVar::kVxErrInt:
      return Motion::kVxIntegral;
    case StateVar::kThetaErrInt:
      return Motion::kPitchIntegral;
    case StateVar::kVzcInt:
      return Motion::kAltitudeIntegral;
  }
  return Motion::kRange;
}

}  // namespace

std::string ModeName(const std::vector<StateVar>& states, const Mode& mode) {
  std::map<Motion, double> share;
  for (std::size_t i = 0; i < states.size(); ++i) {
    share[MotionOf(states[i])] += mode.participation[i];
  }
  std::vector<std::pair<Motion, double>> ranked(share.begin(), share.end());
  std::sort(ranked.begin(), ranked.end(),
            [](const auto& a, const auto& b) { return a.second > b.second; });
  const Motion first = ranked[0].first;
  const bool has_second = ranked.size() > 1 && ranked[1].second >= kSecondShare;
  const Motion second = has_second ? ranked[1].first : first;
  if (std::abs(mode.eigenvalue) < kNeutral_per_s) {
    return first == Motion::kRange ? "neutral: range (nothing feeds back on x)"
                                   : "neutral: altitude datum (z with V_zcI)";
  }
  const std::string with = has_second ? std::string(" (with ") + Name(second) + ")" : "";
  // The airframe's classical names; with the FCS its integrators join the oscillations.
  const bool airframe = std::all_of(states.begin(), states.end(),
                                    [](StateVar v) { return MotionOf(v) <= Motion::kPitch; });
  if (mode.oscillatory()) {
    if (airframe && (first == Motion::kSpeed || second == Motion::kSpeed)) return "phugoid";
    if (airframe && first == Motion::kPitch) return "short period" + with;
    return std::string(Name(first)) + " oscillation" + with;
  }
  return std::string(Name(first)) + (mode.eigenvalue.real() > 0 ? " divergence" : " subsidence") +
         with;
}

std::vector<Mode> ComputeModes(const LinearModel& m) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(m.a);
  const Eigen::VectorXcd lambda = eig.eigenvalues();
  const Eigen::MatrixXcd v = eig.eigenvectors();
  const Eigen::MatrixXcd w = v.inverse();  // rows: left eigenvectors with w v = I
  std::vector<Mode> modes;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    if (lambda[k].imag() < 0) continue;  // its conjugate stands for the pair
    Mode mode;
    mode.eigenvalue = lambda[k];
    mode.wn_radps = std::abs(lambda[k]);
    mode.zeta = mode.wn_radps >= kNeutral_per_s ? -lambda[k].real() / mode.wn_radps
                                                : std::numeric_limits<double>::quiet_NaN();
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
      mode.participation.push_back(std::abs(v(i, k) * w(k, i)));
    }
    const double total = std::accumulate(mode.participation.begin(), mode.participation.end(), 0.0);
    for (double& p : mode.participation) p /= total;
    mode.name = ModeName(m.states, mode);
    modes.push_back(std::move(mode));
  }
  std::sort(modes.begin(), modes.end(),
            [](const Mode& a, const Mode& b) { return a.wn_radps < b.wn_radps; });
  return modes;
}

}  // namespace vtol::analysis
