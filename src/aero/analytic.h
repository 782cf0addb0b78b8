// The analytic force model of TR-64 Appendix A: the tandem-rotor YHC-1A as one equivalent
// rotor at the mean angle of attack of the two, with thrust T, "horizontal" force
// H = H_0 + H_i and parasite drag D_p (eqs. ..A-15), and the point-mass equations
// of motion along and across the flight path (eqs., or their small-angle form
//
//
// Units: the report's own (ft, s, lb, slug, in of stick, rad). Every constant of Appendix A
// and every number of Table A-I is printed in them, and the rotor equations work in
// coefficients, so converting to SI would only add rounding; names carry the unit.
//
// Angles: alpha is the fuselage-reference-plane (FRP) angle of attack, nose up positive;
// alpha_0 the angle between the no-feathering plane (NFP) and the FRP; the rotor (NFP)
// angle of attack is alpha - alpha_0 (Figure A-1). Every rotor force depends on alpha only
// through alpha - alpha_0, so the functions below take that, `alpha_nfp_rad`.
#pragma once

namespace vtol::aero {

inline constexpr double kFpsPerKnot = 1852.0 / 0.3048 / 3600.0;  // international knot
inline constexpr double kFpsPerFpm = 1.0 / 60.0;

// The YHC-1A constants of Appendix A, checked against Table B-I (docs/APPENDIX_A.md).
struct AnalyticConstants {
  // alpha_0: 9.0 deg for V <= 80 kts, 11.25 deg above.
  double alpha0_low_deg = 9.0;
  double alpha0_high_deg = 11.25;
  double alpha0_switch_kts = 80.0;
  // theta_0 = (1.25 dc + 1) deg: blade collective pitch at 3/4 radius per inch of stick.
  double theta0_deg_per_in = 1.25;
  double theta0_at_zero_dc_deg = 1.0;
  double solidity = 0.0593;           // sigma = 3 blades x 1.5 ft chord / (pi x 24.17 ft)
  double lift_slope_per_rad = 5.7;    // a
  double blade_cd0 = 0.012;           // C_D0, blade section profile drag
  double lock_number = 10.0;          // gamma, the blade mass constant
  double tip_speed_fps = 678.0;       // Omega R
  double flat_plate_area_ft2 = 36.7;  // f
  // S, both rotors' swept disk area. Appendix A prints 367 ft^2, a dropped zero: Table B-I
  // gives 3670 ft^2 (341 m^2) = 2 pi (24.17 ft)^2, and only 3670 gives a sane C_T/sigma.
  double disk_area_ft2 = 3670.0;
  double profile_h_factor = 0.45;          // C_H0 = 0.45 sigma C_D0 mu (eq. A-13)
  double air_density_slugpft3 = 0.002377;  // sea level
  double weight_lb = 13400.0;              // gross weight of Table A-I
  double gravity_fps2 = 32.174;            // standard gravity (TR-64 prints no g)
  // Collective stick travel, Table B-I (0 - 12.8 in): a trim outside it does not exist.
  double dc_min_in = 0.0;
  double dc_max_in = 12.8;
};

// How the rotor inflow ratio lambda is found.
enum class InflowModel {
  kExact,   // eq. A-10 solved as it stands (implicit in lambda; C_T from A-8 depends on it)
  kApprox,  // eqs., the report's closed form, meant for mu >= 0.1
};

// Which equations of motion the trim zeroes.
enum class PathEquations {
  kFull,                 // eqs.
  kSmallAngle,           // eqs., the weight term of A-7 taken as mg cos(gamma)
  kSmallAngleAsPrinted,  // with A-7's misprinted mg cos(alpha - alpha_0)
};

// The advance ratio of eq. A-9.
enum class AdvanceRatio {
  kFlightSpeed,  // mu = V / Omega R, the approximation A-9 offers
  kDiskPlane,    // mu = V cos(alpha - alpha_0) / Omega R
};

// Which speed selects alpha_0 (9 or 11.25 deg at the 80 kts switch).
enum class Alpha0Speed {
  kHorizontal,  // V_Horiz of Table A-I
  kAirspeed,    // V along the flight path
};

// A choice of the variants Appendix A leaves open. The defaults reproduce Table A-I
// column (2) best (docs/APPENDIX_A.md has the numbers of every variant).
struct AnalyticVariant {
  InflowModel inflow = InflowModel::kExact;
  PathEquations equations = PathEquations::kFull;
  AdvanceRatio advance_ratio = AdvanceRatio::kFlightSpeed;
  Alpha0Speed alpha0_speed = Alpha0Speed::kHorizontal;
  // alpha_nfp = alpha - sign * alpha_0; +1 as printed (Figure A-1), -1 to test the opposite.
  double alpha0_sign = 1.0;
};

// The rotor and airframe forces at one condition, in the report's axes: T normal to the
// NFP, H in the NFP pointing aft, D_p along the flight velocity, backwards.
struct AnalyticForces {
  double thrust_lb = 0;     // T
  double h_profile_lb = 0;  // H_0
  double h_induced_lb = 0;  // H_i
  double h_lb = 0;          // H = H_0 + H_i (eq. A-5)
  double parasite_lb = 0;   // D_p
  double ct = 0;            // C_T (eq.)
  double mu = 0;            // advance ratio (eq. A-9)
  double lambda = 0;        // inflow ratio with respect to the NFP (eq.)
  double theta0_rad = 0;    // blade collective pitch at 3/4 radius
  double a0_rad = 0, a1_rad = 0, b1_rad = 0;  // blade flapping (under eq. A-14)
  int inflow_roots = 0;  // exact inflow: roots of A-10 found (>1: momentum theory
                         // multi-valued, the vortex-ring region)
  bool valid = false;    // false: no inflow solution (see `reason`)
  const char* reason = "";
};

// Blade collective pitch theta_0 from the collective stick, (1.25 dc + 1) deg.
double Theta0Rad(const AnalyticConstants& k, double dc_in);

// alpha_0 for a speed (kts), rad.
double Alpha0Rad(const AnalyticConstants& k, double v_kts);

// Forces at speed V along the flight path, rotor angle of attack alpha - alpha_0, and
// collective stick dc (eqs. A-8..A-15).
AnalyticForces ComputeAnalyticForces(const AnalyticConstants& k, const AnalyticVariant& variant,
                                     double v_fps, double alpha_nfp_rad, double dc_in);

// The accelerations of the point mass along and across the flight path.
struct PathAccelerations {
  double v_dot_fps2 = 0;        // dV/dt (eq.)
  double v_gamma_dot_fps2 = 0;  // V dgamma/dt, the normal acceleration (eq.)
};

// Eqs. A-1/A-2 (or) divided by m, for the given forces and flight path angle gamma
// (positive climbing).
PathAccelerations ComputePathAccelerations(const AnalyticConstants& k,
                                           const AnalyticVariant& variant, const AnalyticForces& f,
                                           double alpha_nfp_rad, double gamma_rad);

}  // namespace vtol::aero
