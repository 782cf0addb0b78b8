#include "aero/analytic_trim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace vtol::aero {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The unknowns: x[0] = alpha - alpha_0 (rad), x[1] = dc (in).
using Vec2 = std::array<double, 2>;

struct Evaluation {
  AnalyticForces forces;
  PathAccelerations acc;
  Vec2 r{};  // the residual accelerations in g
  bool valid = false;
};

class TrimProblem {
 public:
  TrimProblem(const AnalyticConstants& k, const AnalyticVariant& v, double v_fps, double gamma_rad)
      : k_(k), variant_(v), v_fps_(v_fps), gamma_rad_(gamma_rad) {}

  Evaluation Evaluate(const Vec2& x) const {
    Evaluation e;
    e.forces = ComputeAnalyticForces(k_, variant_, v_fps_, x[0], x[1]);
    if (!e.forces.valid) return e;
    e.acc = ComputePathAccelerations(k_, variant_, e.forces, x[0], gamma_rad_);
    e.r = {e.acc.v_dot_fps2 / k_.gravity_fps2, e.acc.v_gamma_dot_fps2 / k_.gravity_fps2};
    e.valid = std::isfinite(e.r[0]) && std::isfinite(e.r[1]);
    return e;
  }

 private:
  const AnalyticConstants& k_;
  const AnalyticVariant& variant_;
  double v_fps_, gamma_rad_;
};

double Norm2(const Vec2& r) {
  return r[0] * r[0] + r[1] * r[1];
}
double MaxAbs(const Vec2& r) {
  return std::max(std::abs(r[0]), std::abs(r[1]));
}

// The collective that zeroes the normal acceleration (eq. A-2) at one rotor angle of
// attack, by bisection (the thrust grows with dc); NaN if none within the search range.
double BalanceNormalForce(const TrimProblem& problem, double alpha_nfp_rad,
                          const AnalyticTrimSettings& s) {
  double lo = s.dc_search_min_in, hi = s.dc_search_max_in;
  const Evaluation e_lo = problem.Evaluate({alpha_nfp_rad, lo});
  const Evaluation e_hi = problem.Evaluate({alpha_nfp_rad, hi});
  if (!e_lo.valid || !e_hi.valid || e_lo.r[1] > 0.0 || e_hi.r[1] < 0.0) return std::nan("");
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Evaluation e = problem.Evaluate({alpha_nfp_rad, mid});
    if (!e.valid) return std::nan("");
    (e.r[1] < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The starting point for Newton: along alpha - alpha_0 from 0 outwards in steps of half a
// degree, the collective that holds the normal balance, until the along-path acceleration
// (eq. A-1) changes sign. The bracket nearest alpha - alpha_0 = 0 is the trim of the
// least-tilted rotor; a second, steeper one appears near the top speed (docs/APPENDIX_A.md).
std::optional<Vec2> BracketTrim(const TrimProblem& problem, const AnalyticTrimSettings& s) {
  constexpr double kStepRad = 0.5 * kRadPerDeg;
  const int steps = static_cast<int>(s.alpha_nfp_limit_deg * kRadPerDeg / kStepRad);
  std::optional<Vec2> best;
  for (double side : {-1.0, 1.0}) {
    double prev_alpha = 0, prev_dc = BalanceNormalForce(problem, 0.0, s), prev_r = std::nan("");
    if (!std::isnan(prev_dc)) prev_r = problem.Evaluate({0.0, prev_dc}).r[0];
    for (int i = 1; i <= steps; ++i) {
      const double alpha = side * kStepRad * i;
      if (best && std::abs(alpha) >= std::abs((*best)[0])) break;
      const double dc = BalanceNormalForce(problem, alpha, s);
      const double r = std::isnan(dc) ? std::nan("") : problem.Evaluate({alpha, dc}).r[0];
      if (!std::isnan(r) && !std::isnan(prev_r) && (r < 0.0) != (prev_r < 0.0)) {
        const double t = prev_r / (prev_r - r);  // linear interpolation in the bracket
        best = Vec2{prev_alpha + t * (alpha - prev_alpha), prev_dc + t * (dc - prev_dc)};
        break;
      }
      prev_alpha = alpha, prev_dc = dc, prev_r = r;
    }
  }
  return best;
}

}  // namespace

const char* ToString(AnalyticTrimStatus status) {
  switch (status) {
    case AnalyticTrimStatus::kConverged:
      return "converged";
    case AnalyticTrimStatus::kOutsideCollectiveTravel:
      return "outside collective travel";
    case AnalyticTrimStatus::kNoTrim:
      return "no trim";
    case AnalyticTrimStatus::kNoConvergence:
      return "no convergence";
    case AnalyticTrimStatus::kNoInflow:
      return "no inflow solution";
  }
  return "?";
}

AnalyticTrim SolveAnalyticTrim(const AnalyticConstants& k, const AnalyticVariant& variant,
                               double v_horizontal_kts, double climb_fpm,
                               const AnalyticTrimSettings& settings) {
  AnalyticTrim out;
  const double vh_fps = v_horizontal_kts * kFpsPerKnot, vc_fps = climb_fpm * kFpsPerFpm;
  out.v_fps = std::hypot(vh_fps, vc_fps);
  out.gamma_rad = std::atan2(vc_fps, vh_fps);  // 0 in hover
  const double alpha0_kts =
      variant.alpha0_speed == Alpha0Speed::kHorizontal ? v_horizontal_kts : out.v_fps / kFpsPerKnot;
  out.alpha0_rad = Alpha0Rad(k, alpha0_kts);

  const TrimProblem problem(k, variant, out.v_fps, out.gamma_rad);
  const double alpha_limit_rad = settings.alpha_nfp_limit_deg * kRadPerDeg;
  auto clamp = [&](Vec2 x) {
    x[0] = std::clamp(x[0], -alpha_limit_rad, alpha_limit_rad);
    x[1] = std::clamp(x[1], settings.dc_search_min_in, settings.dc_search_max_in);
    return x;
  };

  const std::optional<Vec2> start = BracketTrim(problem, settings);
  if (!start) {
    out.status = AnalyticTrimStatus::kNoTrim;
    out.reason = "no rotor angle of attack within +-" +
                 std::to_string(static_cast<int>(settings.alpha_nfp_limit_deg)) +
                 " deg balances both eqs. A-1 and A-2 (at any collective from " +
                 std::to_string(static_cast<int>(settings.dc_search_min_in)) + " to " +
                 std::to_string(static_cast<int>(settings.dc_search_max_in)) + " in)";
    return out;
  }
  Vec2 x = *start;
  Evaluation e = problem.Evaluate(x);
  constexpr Vec2 kStep = {1e-6, 1e-5};  // rad, in: central differences
  for (; out.iterations < settings.max_iterations && e.valid; ++out.iterations) {
    if (MaxAbs(e.r) < settings.tolerance_g) break;
    // Jacobian d r / d x by central differences.
    double jac[2][2];
    for (int j = 0; j < 2; ++j) {
      Vec2 xp = x, xm = x;
      xp[j] += kStep[j];
      xm[j] -= kStep[j];
      const Evaluation ep = problem.Evaluate(xp), em = problem.Evaluate(xm);
      if (!ep.valid || !em.valid) {
        e.valid = false;
        break;
      }
      for (int i = 0; i < 2; ++i) jac[i][j] = (ep.r[i] - em.r[i]) / (2.0 * kStep[j]);
    }
    if (!e.valid) break;
    const double det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
    if (!std::isfinite(det) || std::abs(det) < 1e-14) break;
    const Vec2 dx = {-(jac[1][1] * e.r[0] - jac[0][1] * e.r[1]) / det,
                     -(-jac[1][0] * e.r[0] + jac[0][0] * e.r[1]) / det};
    // Backtracking: halve the step until the residual falls.
    double t = 1.0;
    Vec2 x_new = x;
    Evaluation e_new;
    for (int halving = 0; halving < 30; ++halving, t *= 0.5) {
      x_new = clamp({x[0] + t * dx[0], x[1] + t * dx[1]});
      e_new = problem.Evaluate(x_new);
      if (e_new.valid && Norm2(e_new.r) < Norm2(e.r)) break;
    }
    if (!e_new.valid || Norm2(e_new.r) >= Norm2(e.r)) break;  // stalled
    x = x_new;
    e = e_new;
  }

  out.alpha_nfp_rad = x[0];
  out.dc_in = x[1];
  out.alpha_rad = x[0] + variant.alpha0_sign * out.alpha0_rad;
  out.theta_rad = out.alpha_rad + out.gamma_rad;
  out.forces = e.forces;
  out.residual = e.acc;
  if (!e.forces.valid) {
    out.status = AnalyticTrimStatus::kNoInflow;
    out.reason = e.forces.reason;
    return out;
  }
  if (!e.valid || MaxAbs(e.r) >= settings.tolerance_g) {
    out.status = AnalyticTrimStatus::kNoConvergence;
    out.reason = "Newton stalled from a bracketed start: residual " + std::to_string(MaxAbs(e.r)) +
                 " g after " + std::to_string(out.iterations) + " iterations";
    return out;
  }
  if (out.dc_in < k.dc_min_in || out.dc_in > k.dc_max_in) {
    out.status = AnalyticTrimStatus::kOutsideCollectiveTravel;
    out.reason = "the trim needs dc = " + std::to_string(out.dc_in) +
                 " in, outside the collective travel of Table B-I";
    return out;
  }
  out.status = AnalyticTrimStatus::kConverged;
  if (variant.inflow == InflowModel::kApprox && out.forces.mu < 0.1) {
    out.reason = "approximate inflow (eq. A-11) used below mu = 0.1, where it does not hold";
  } else if (out.forces.inflow_roots > 1) {
    out.reason = "eq. A-10 has several roots here (vortex ring); the upper one was taken";
  }
  return out;
}

}  // namespace vtol::aero
