#include "aero/analytic.h"

#include <cmath>
#include <numbers>

namespace vtol::aero {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// C_T of eq. A-8 for a given inflow ratio: linear in lambda.
double ThrustCoefficient(const AnalyticConstants& k, double theta0_rad, double mu, double lambda) {
  return 0.5 * k.solidity * k.lift_slope_per_rad *
         (theta0_rad / 3.0 * (1.0 + 1.5 * mu * mu) - 0.5 * lambda);
}

struct Inflow {
  double lambda = 0;
  double ct = 0;
  int roots = 0;
};

// Eq. A-10 with C_T from A-8, multiplied through by 2 sqrt(mu^2 + lambda^2) so that it has
// no pole at mu = lambda = 0 (hover):
//   G(lambda) = 2 (lambda + mu tan(alpha_nfp)) sqrt(mu^2 + lambda^2) - C_T(lambda) = 0.
// G -> +inf as lambda -> +inf and -inf as lambda -> -inf, so a root always exists; in
// steep descent (the vortex ring) there can be three. We scan from the top and take the
// largest root, the branch continuous with hover and climb, and count the sign changes.
Inflow SolveExactInflow(const AnalyticConstants& k, double theta0_rad, double mu,
                        double alpha_nfp_rad) {
  const double mu_tan = mu * std::tan(alpha_nfp_rad);
  auto g = [&](double lambda) {
    return 2.0 * (lambda + mu_tan) * std::sqrt(mu * mu + lambda * lambda) -
           ThrustCoefficient(k, theta0_rad, mu, lambda);
  };
  constexpr double kTop = 0.6, kStep = 0.004;  // |lambda| of a helicopter is < 0.2
  constexpr int kSteps = 300;                  // down to lambda = -0.6
  Inflow out;
  double hi = kTop, g_hi = g(hi);
  double root_lo = 0, root_hi = 0;
  for (int i = 1; i <= kSteps; ++i) {
    const double lo = kTop - kStep * i, g_lo = g(lo);
    if ((g_lo < 0.0) != (g_hi < 0.0) && ++out.roots == 1) root_lo = lo, root_hi = hi;
    hi = lo, g_hi = g_lo;
  }
  if (out.roots == 0) return out;
  // Bisection to the last bit: deterministic, and smooth enough in the inputs for the trim
  // solver's finite-difference Jacobian.
  double g_root_hi = g(root_hi);
  for (int i = 0; i < 200 && root_hi - root_lo > 1e-16; ++i) {
    const double mid = 0.5 * (root_lo + root_hi), g_mid = g(mid);
    if ((g_mid < 0.0) == (g_root_hi < 0.0)) {
      root_hi = mid, g_root_hi = g_mid;
    } else {
      root_lo = mid;
    }
  }
  out.lambda = 0.5 * (root_lo + root_hi);
  out.ct = ThrustCoefficient(k, theta0_rad, mu, out.lambda);
  return out;
}

// Eqs. A-12 then A-11: C_T in closed form, then lambda from it.
Inflow ApproxInflow(const AnalyticConstants& k, double theta0_rad, double mu,
                    double alpha_nfp_rad) {
  const double sa2 = 0.5 * k.solidity * k.lift_slope_per_rad;
  Inflow out;
  out.ct = sa2 / (1.0 + k.solidity * k.lift_slope_per_rad / (8.0 * mu)) *
           (theta0_rad / 3.0 * (1.0 + 1.5 * mu * mu) + 0.5 * mu * alpha_nfp_rad);
  out.lambda = -mu * alpha_nfp_rad + out.ct / (2.0 * mu);
  out.roots = 1;
  return out;
}

}  // namespace

double Theta0Rad(const AnalyticConstants& k, double dc_in) {
  return (k.theta0_deg_per_in * dc_in + k.theta0_at_zero_dc_deg) * kRadPerDeg;
}

double Alpha0Rad(const AnalyticConstants& k, double v_kts) {
  return (v_kts <= k.alpha0_switch_kts ? k.alpha0_low_deg : k.alpha0_high_deg) * kRadPerDeg;
}

AnalyticForces ComputeAnalyticForces(const AnalyticConstants& k, const AnalyticVariant& variant,
                                     double v_fps, double alpha_nfp_rad, double dc_in) {
  AnalyticForces f;
  f.theta0_rad = Theta0Rad(k, dc_in);
  f.mu = v_fps / k.tip_speed_fps;  // eq. A-9
  if (variant.advance_ratio == AdvanceRatio::kDiskPlane) f.mu *= std::cos(alpha_nfp_rad);

  Inflow inflow;
  if (variant.inflow == InflowModel::kExact) {
    inflow = SolveExactInflow(k, f.theta0_rad, f.mu, alpha_nfp_rad);
    if (inflow.roots == 0) {
      f.reason = "eq. A-10 has no root with |lambda| < 0.6";
      return f;
    }
  } else {
    if (f.mu < 1e-6) {
      f.reason = "eqs. A-11/A-12 divide by mu: undefined in hover";
      return f;
    }
    inflow = ApproxInflow(k, f.theta0_rad, f.mu, alpha_nfp_rad);
  }
  f.lambda = inflow.lambda;
  f.ct = inflow.ct;
  f.inflow_roots = inflow.roots;

  // Blade flapping, with respect to the NFP (under eq. A-14).
  const double mu = f.mu, lam = f.lambda, th = f.theta0_rad;
  f.a0_rad = 0.5 * k.lock_number * (0.25 * th * (1.0 + mu * mu) - lam / 3.0);
  f.a1_rad = (8.0 / 3.0 * mu * (th - 0.75 * lam)) / (1.0 - 0.5 * mu * mu);
  f.b1_rad = (4.0 / 3.0 * mu * f.a0_rad) / (1.0 + 0.5 * mu * mu);
  const double a0 = f.a0_rad, a1 = f.a1_rad, b1 = f.b1_rad;

  const double ch0 = k.profile_h_factor * k.solidity * k.blade_cd0 * mu;  // eq. A-13
  const double chi = 0.5 * k.solidity * k.lift_slope_per_rad *
                     (th / 3.0 * a1 + 0.5 * mu * lam * th - 0.75 * lam * a1 + 0.25 * mu * a1 * a1 -
                      a0 * b1 / 6.0 + 0.25 * mu * a0 * a0);  // eq. A-14

  const double force_scale_lb =
      k.air_density_slugpft3 * k.disk_area_ft2 * k.tip_speed_fps * k.tip_speed_fps;
  f.thrust_lb = f.ct * force_scale_lb;  // eq. A-8
  f.h_profile_lb = ch0 * force_scale_lb;
  f.h_induced_lb = chi * force_scale_lb;
  f.h_lb = f.h_profile_lb + f.h_induced_lb;  // eq. A-5
  // Eq. A-15: C_Dp = D_p / (q S) = f / S, so D_p = q f whatever S is.
  f.parasite_lb = 0.5 * k.air_density_slugpft3 * v_fps * v_fps * k.flat_plate_area_ft2;
  f.valid = true;
  return f;
}

PathAccelerations ComputePathAccelerations(const AnalyticConstants& k,
                                           const AnalyticVariant& variant, const AnalyticForces& f,
                                           double alpha_nfp_rad, double gamma_rad) {
  const double mass_slug = k.weight_lb / k.gravity_fps2;
  const double w = k.weight_lb;
  double along_lb = 0, across_lb = 0;
  if (variant.equations == PathEquations::kFull) {
    along_lb = -f.parasite_lb - f.h_lb * std::cos(alpha_nfp_rad) -
               f.thrust_lb * std::sin(alpha_nfp_rad) - w * std::sin(gamma_rad);
    across_lb = f.thrust_lb * std::cos(alpha_nfp_rad) - f.h_lb * std::sin(alpha_nfp_rad) -
                w * std::cos(gamma_rad);
  } else {
    along_lb =
        -f.parasite_lb - f.h_lb - f.thrust_lb * alpha_nfp_rad - w * std::sin(gamma_rad);
    // A-7 prints mg cos(alpha - alpha_0), but the small-angle limit of A-2 is mg cos(gamma):
    // a misprint, kept only as a variant to show what it gives.
    const double weight_angle_rad =
        variant.equations == PathEquations::kSmallAngleAsPrinted ? alpha_nfp_rad : gamma_rad;
    across_lb = f.thrust_lb - w * std::cos(weight_angle_rad);
  }
  return {along_lb / mass_slug, across_lb / mass_slug};
}

}  // namespace vtol::aero
