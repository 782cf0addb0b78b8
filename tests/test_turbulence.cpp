// The turbulence shaping filters against the analytic spectra of MIL-F-8785C: the exact
// discretization keeps the variance sigma^2 (the stationary covariance, and a long sample's
// variance within 3 %), and a Welch estimate of a long sample's spectrum lies within 10 % of
// the analytic Dryden and von Kármán spectra over two decades about the corner frequency
// V / L, at two time steps (up to 10 V / L, where the sampling aliases under 1 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "sim/turbulence.h"

namespace vtol::test {
namespace {

using sim::GustAxis;
using sim::TurbulenceForm;

constexpr double kSigma = 1.5, kScale = 25, kSpeed = 25;  // corner V / L = 1 rad/s

// In-place radix-2 FFT (size a power of two).
void Fft(std::vector<std::complex<double>>& x) {
  const std::size_t n = x.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> w = std::polar(1.0, -2 * M_PI / static_cast<double>(len));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1;
      for (std::size_t k = 0; k < len / 2; ++k, wk *= w) {
        const std::complex<double> a = x[i + k], b = x[i + k + len / 2] * wk;
        x[i + k] = a + b;
        x[i + k + len / 2] = a - b;
      }
    }
  }
}

// A sample of the gust, started in the stationary distribution.
std::vector<double> Sample(const sim::GustFilter& f, std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const auto draw = [&] { return sim::GustNormals{normal(rng), normal(rng), normal(rng)}; };
  sim::GustState x = sim::StationaryGust(f, draw());
  std::vector<double> y(count);
  for (double& v : y) {
    v = sim::GustOf(f, x);
    x = sim::AdvanceGust(f, x, draw());
  }
  return y;
}

// Welch's one-sided spectrum in rad/s: Hann-windowed segments of `n` samples, half
// overlapping, |FFT|^2 averaged; element k is at omega = 2 pi k / (n dt).
std::vector<double> Welch(const std::vector<double>& y, std::size_t n, double dt) {
  std::vector<double> window(n), psd(n / 2 + 1, 0.0);
  double power = 0;
  for (std::size_t i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(i) / static_cast<double>(n));
    power += window[i] * window[i];
  }
  std::size_t segments = 0;
  std::vector<std::complex<double>> x(n);
  for (std::size_t start = 0; start + n <= y.size(); start += n / 2, ++segments) {
    for (std::size_t i = 0; i < n; ++i) x[i] = y[start + i] * window[i];
    Fft(x);
    for (std::size_t k = 0; k < psd.size(); ++k) psd[k] += std::norm(x[k]);
  }
  // Per Hz one-sided: 2 dt |X|^2 / sum w^2; per rad/s: divided by 2 pi.
  for (double& p : psd) p *= 2 * dt / power / static_cast<double>(segments) / (2 * M_PI);
  return psd;
}

struct Case {
  TurbulenceForm form;
  GustAxis axis;
  double dt_s;
};

class TurbulenceSpectrum : public ::testing::TestWithParam<Case> {};

TEST_P(TurbulenceSpectrum, MatchesTheAnalyticSpectrumOverTwoDecades) {
  const Case c = GetParam();
  const sim::GustFilter f =
      sim::DiscretizeGustFilter(c.form, c.axis, kSigma, kScale, kSpeed, c.dt_s);
  // The stationary variance of the discrete filter is sigma^2 exactly (to rounding).
  double variance = 0;
  for (int i = 0; i < f.order; ++i) {
    double row = 0;  // (c L)_i, L the stationary covariance's Cholesky factor
    for (int j = i; j < f.order; ++j) row += f.c[j] * f.stationary_chol[j * 3 + i];
    variance += row * row;
  }
  EXPECT_NEAR(variance, kSigma * kSigma, 1e-9 * kSigma * kSigma);

  // Segments of about 160 s and 200 s (bins 0.04 and 0.03 rad/s apart), 1,500 of them.
  const std::size_t n = c.dt_s < 0.03 ? 16384 : 4096;
  const std::vector<double> y = Sample(f, 1500 * n / 2 * 2, 7);
  double sum = 0, squares = 0;
  for (const double v : y) sum += v;
  const double mean = sum / static_cast<double>(y.size());
  for (const double v : y) squares += (v - mean) * (v - mean);
  const double sample_variance = squares / static_cast<double>(y.size() - 1);
  EXPECT_NEAR(sample_variance, kSigma * kSigma, 0.03 * kSigma * kSigma);
  RecordProperty("variance_ratio", std::to_string(sample_variance / (kSigma * kSigma)));

  const std::vector<double> psd = Welch(y, n, c.dt_s);
  const double d_omega = 2 * M_PI / (static_cast<double>(n) * c.dt_s);
  const double corner = kSpeed / kScale;
  double worst = 0;
  // Ten bands a decade from corner / 10 to corner * 10, each the mean over its bins.
  for (int band = 0; band < 20; ++band) {
    const double lo = corner / 10 * std::pow(10.0, band / 10.0);
    const double hi = lo * std::pow(10.0, 0.1);
    double estimate = 0, analytic = 0;
    int bins = 0;
    for (std::size_t k = 1; k < psd.size(); ++k) {
      const double omega = static_cast<double>(k) * d_omega;
      if (omega < lo || omega >= hi) continue;
      estimate += psd[k];
      analytic += sim::TurbulencePsd(c.form, c.axis, kSigma, kScale, kSpeed, omega);
      ++bins;
    }
    ASSERT_GT(bins, 0) << lo;
    EXPECT_NEAR(estimate / analytic, 1.0, 0.10)
        << "band " << lo << "-" << hi << " rad/s, " << bins << " bins";
    worst = std::max(worst, std::abs(estimate / analytic - 1));
  }
  RecordProperty("worst_band_deviation", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(
    FormsAxesAndSteps, TurbulenceSpectrum,
    ::testing::Values(Case{TurbulenceForm::kDryden, GustAxis::kLongitudinal, 0.01},
                      Case{TurbulenceForm::kDryden, GustAxis::kVertical, 0.01},
                      Case{TurbulenceForm::kVonKarman, GustAxis::kLongitudinal, 0.01},
                      Case{TurbulenceForm::kVonKarman, GustAxis::kVertical, 0.01},
                      Case{TurbulenceForm::kDryden, GustAxis::kLongitudinal, 0.05},
                      Case{TurbulenceForm::kDryden, GustAxis::kVertical, 0.05},
                      Case{TurbulenceForm::kVonKarman, GustAxis::kLongitudinal, 0.05},
                      Case{TurbulenceForm::kVonKarman, GustAxis::kVertical, 0.05}),
    [](const ::testing::TestParamInfo<Case>& param) {
      const Case& c = param.param;
      return std::string(c.form == TurbulenceForm::kDryden ? "Dryden" : "VonKarman") +
             (c.axis == GustAxis::kLongitudinal ? "U" : "W") + "_dt" +
             std::to_string(static_cast<int>(std::lround(c.dt_s * 1000))) + "ms";
    });

// MIL-F-8785C's low-altitude figures, worked by hand in its units (ft, ft/s): at 100 ft
// k = 0.177 + 0.0823 = 0.2593, L_u = 100 / k^1.2 = 505.17 ft, sigma_u / sigma_w = k^-0.4 =
// 1.71585; at 1,000 ft and above, L_u = L_w = 1,000 ft and sigma_u = sigma_w.
TEST(TurbulenceScales, LowAltitudeModelAsMilF8785CGivesIt) {
  const double w20 = 30 * 1852.0 / 3600.0;  // moderate
  EXPECT_NEAR(sim::Wind20Of(sim::TurbulenceIntensity::kModerate), w20, 1e-12);
  const sim::TurbulenceScales low = sim::LowAltitudeScales(100 * 0.3048, w20);
  EXPECT_NEAR(low.scale_w_m, 30.48, 1e-9);
  EXPECT_NEAR(low.scale_u_m / 0.3048, 100 / std::pow(0.2593, 1.2), 1e-9);
  EXPECT_NEAR(low.scale_u_m / 0.3048, 505.17, 0.01);
  EXPECT_NEAR(low.sigma_w_mps, 0.1 * w20, 1e-12);
  EXPECT_NEAR(low.sigma_u_mps / low.sigma_w_mps, 1.71585, 1e-5);
  const sim::TurbulenceScales top = sim::LowAltitudeScales(2000, w20);  // held at 1,000 ft
  EXPECT_NEAR(top.scale_u_m, 304.8, 1e-9);
  EXPECT_NEAR(top.scale_w_m, 304.8, 1e-9);
  EXPECT_NEAR(top.sigma_u_mps, top.sigma_w_mps, 1e-12);
  EXPECT_NEAR(sim::LowAltitudeScales(0, w20).scale_w_m, 3.048, 1e-12);  // held at 10 ft
}

// The 1-cosine gust against its closed form: zero at both ends, A/2 at a quarter, A at the
// middle, and A L / 2 in all (the integral, by the trapezoid rule on a fine grid).
TEST(TurbulenceScales, OneMinusCosineGustIsItsClosedForm) {
  constexpr double kA = 4, kL = 120;
  EXPECT_EQ(sim::OneMinusCosineGust(kA, kL, -1), 0);
  EXPECT_NEAR(sim::OneMinusCosineGust(kA, kL, 0), 0, 1e-15);
  EXPECT_NEAR(sim::OneMinusCosineGust(kA, kL, kL / 4), kA / 2, 1e-12);
  EXPECT_NEAR(sim::OneMinusCosineGust(kA, kL, kL / 2), kA, 1e-12);
  EXPECT_NEAR(sim::OneMinusCosineGust(kA, kL, kL), 0, 1e-12);
  EXPECT_EQ(sim::OneMinusCosineGust(kA, kL, kL + 1), 0);
  constexpr int kSteps = 12000;
  double area = 0;
  for (int i = 0; i < kSteps; ++i) {
    const double a = kL * i / kSteps, b = kL * (i + 1) / kSteps;
    area +=
        0.5 * (b - a) * (sim::OneMinusCosineGust(kA, kL, a) + sim::OneMinusCosineGust(kA, kL, b));
  }
  EXPECT_NEAR(area, kA * kL / 2, 1e-9);
}

}  // namespace
}  // namespace vtol::test
