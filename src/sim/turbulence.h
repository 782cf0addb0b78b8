// Continuous turbulence as MIL-F-8785C and MIL-HDBK-1797 model it: the longitudinal gust u_g
// and the vertical gust w_g of a field frozen in the air and flown through at the
// air-relative speed V. Each is white noise through a shaping filter whose output spectrum
// is Dryden's or (by MIL-HDBK-1797's rational approximation) von Kármán's, with intensity
// sigma and scale length L.
//
// The filter is discretized exactly: its state at the steps of dt is a Gauss-Markov
// sequence x[k+1] = A x[k] + G n[k], with A = e^(F dt) and G the Cholesky factor of the
// covariance the white noise adds over one step (Van Loan's method), so the sampled gust has
// the continuous process's autocorrelation at every lag - and its spectrum, aliased only by
// the sampling - at any dt. A forward-Euler filter would have neither.
#pragma once

#include <array>

namespace vtol::sim {

enum class TurbulenceForm { kDryden, kVonKarman };
enum class GustAxis { kLongitudinal, kVertical };  // u_g, w_g

// The analytic one-sided spectrum in time frequency omega (rad/s), whose integral over
// omega from 0 to infinity is sigma^2: the spatial spectrum Phi(Omega) of MIL-F-8785C at
// Omega = omega / V, divided by V.
double TurbulencePsd(TurbulenceForm form, GustAxis axis, double sigma_mps, double scale_m,
                     double speed_mps, double omega_radps);

// A shaping filter of order 1 to 3, discretized for one step: x[k+1] = a x[k] + g n[k] with
// n standard normal, gust = c x.
struct GustFilter {
  int order = 0;
  std::array<double, 9> a{};  // row-major, order x order
  std::array<double, 9> g{};  // lower triangular
  std::array<double, 3> c{};
  std::array<double, 9> stationary_chol{};  // Cholesky factor of x's stationary covariance
};

// Throws std::invalid_argument unless sigma >= 0 and L, V, dt > 0.
GustFilter DiscretizeGustFilter(TurbulenceForm form, GustAxis axis, double sigma_mps,
                                double scale_m, double speed_mps, double dt_s);

using GustState = std::array<double, 3>;
using GustNormals = std::array<double, 3>;  // the first `order` are used

// The state one step on, driven by `n`.
GustState AdvanceGust(const GustFilter& f, const GustState& x, const GustNormals& n);
// A state drawn from the stationary distribution (the turbulence already developed).
GustState StationaryGust(const GustFilter& f, const GustNormals& n);
double GustOf(const GustFilter& f, const GustState& x);

// MIL-F-8785C's low-altitude model (below 1,000 ft): the scale lengths and intensities at
// altitude h from the wind speed W20 at 20 ft (6.1 m):
//   L_w = h,  L_u = h / (0.177 + 0.000823 h)^1.2        (h in ft)
//   sigma_w = 0.1 W20,  sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4
// h is held within [10 ft, 1000 ft], where the model is defined.
struct TurbulenceScales {
  double sigma_u_mps = 0, sigma_w_mps = 0;
  double scale_u_m = 0, scale_w_m = 0;
};
TurbulenceScales LowAltitudeScales(double altitude_m, double w20_mps);

// MIL-F-8785C's W20 for light, moderate and severe turbulence: 15, 30 and 45 kt.
enum class TurbulenceIntensity { kLight, kModerate, kSevere };
double Wind20Of(TurbulenceIntensity intensity);

// A discrete "1-cosine" gust of amplitude A over the distance L flown through it:
// A/2 (1 - cos(2 pi s / L)) for 0 <= s <= L, 0 elsewhere (peak A at s = L/2; the gust
// gradient distance of CS-25.341 is L/2).
double OneMinusCosineGust(double amplitude_mps, double length_m, double s_m);

}  // namespace vtol::sim
