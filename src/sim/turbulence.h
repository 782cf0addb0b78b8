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

}  // namespace vtol::sim
