#include "sim/turbulence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace vtol::sim {
namespace {

// A small dense square matrix, row-major.
struct Matrix {
  int n = 0;
  std::vector<double> v;
  explicit Matrix(int size) : n(size), v(static_cast<std::size_t>(size * size), 0.0) {}
  double& operator()(int i, int j) { return v[static_cast<std::size_t>(i * n + j)]; }
  double operator()(int i, int j) const { return v[static_cast<std::size_t>(i * n + j)]; }
};

Matrix Multiply(const Matrix& a, const Matrix& b) {
  Matrix m(a.n);
  for (int i = 0; i < a.n; ++i) {
    for (int k = 0; k < a.n; ++k) {
      for (int j = 0; j < a.n; ++j) m(i, j) += a(i, k) * b(k, j);
    }
  }
  return m;
}

Matrix Transpose(const Matrix& a) {
  Matrix t(a.n);
  for (int i = 0; i < a.n; ++i) {
    for (int j = 0; j < a.n; ++j) t(j, i) = a(i, j);
  }
  return t;
}

// e^M by scaling and squaring of a Taylor series: M is at most 6 x 6 and scaled to a norm
// under 1/2, where 20 terms are exact to rounding.
Matrix Exponential(const Matrix& m) {
  double norm = 0;
  for (int i = 0; i < m.n; ++i) {
    double row = 0;
    for (int j = 0; j < m.n; ++j) row += std::abs(m(i, j));
    norm = std::max(norm, row);
  }
  const int squarings = norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0;
  Matrix scaled = m;
  for (double& x : scaled.v) x = std::ldexp(x, -squarings);
  Matrix sum(m.n), term(m.n);
  for (int i = 0; i < m.n; ++i) sum(i, i) = term(i, i) = 1;
  for (int k = 1; k <= 20; ++k) {
    term = Multiply(term, scaled);
    for (double& x : term.v) x /= k;
    for (std::size_t i = 0; i < sum.v.size(); ++i) sum.v[i] += term.v[i];
  }
  for (int s = 0; s < squarings; ++s) sum = Multiply(sum, sum);
  return sum;
}

// Lower-triangular L with L L^T = p, p symmetric positive semi-definite (a zero pivot, from
// a direction the noise does not reach in one step, gives a zero column).
std::array<double, 9> Cholesky(const Matrix& p) {
  std::array<double, 9> l{};
  const int n = p.n;
  for (int j = 0; j < n; ++j) {
    double d = p(j, j);
    for (int k = 0; k < j; ++k) d -= l[j * 3 + k] * l[j * 3 + k];
    const double pivot = d > 0 ? std::sqrt(d) : 0;
    l[j * 3 + j] = pivot;
    for (int i = j + 1; i < n; ++i) {
      double s = p(i, j);
      for (int k = 0; k < j; ++k) s -= l[i * 3 + k] * l[j * 3 + k];
      l[i * 3 + j] = pivot > 0 ? s / pivot : 0;
    }
  }
  return l;
}

// The shaping filter in the normalized variable p = T s (T = L / V): gain sqrt(k T / pi)
// sigma, numerator and denominator coefficients of p^0, p^1, ...
struct ShapingFilter {
  double k;  // 2 for u_g, 1 for w_g (MIL-F-8785C's spectra)
  std::vector<double> num, den;
};

ShapingFilter FilterOf(TurbulenceForm form, GustAxis axis) {
  const bool u = axis == GustAxis::kLongitudinal;
  if (form == TurbulenceForm::kDryden) {
    if (u) return {2, {1}, {1, 1}};
    return {1, {1, std::sqrt(3.0)}, {1, 2, 1}};
  }
  // MIL-HDBK-1797's rational approximations of the von Kármán forms.
  if (u) return {2, {1, 0.25}, {1, 1.357, 0.1987}};
  return {1, {1, 2.7478, 0.3398}, {1, 2.9958, 1.9754, 0.1539}};
}

// The stationary covariance P = A P A^T + Q, summed by doubling: P_2k = P_k + A^k P_k A^kT,
// done once A^k has decayed.
Matrix StationaryCovariance(const Matrix& a, const Matrix& q) {
  Matrix p = q, power = a;
  for (int i = 0; i < 80; ++i) {
    const Matrix add = Multiply(Multiply(power, p), Transpose(power));
    double largest = 0, change = 0;
    for (std::size_t k = 0; k < p.v.size(); ++k) {
      largest = std::max(largest, std::abs(p.v[k]));
      change = std::max(change, std::abs(add.v[k]));
      p.v[k] += add.v[k];
    }
    if (change <= 1e-17 * largest) break;
    power = Multiply(power, power);
  }
  return p;
}

}  // namespace

double TurbulencePsd(TurbulenceForm form, GustAxis axis, double sigma, double scale_m,
                     double speed_mps, double omega) {
  const double l = scale_m, big_omega = omega / speed_mps;  // spatial frequency, rad/m
  const double s2 = sigma * sigma;
  double phi = 0;
  if (form == TurbulenceForm::kDryden) {
    const double lo2 = (l * big_omega) * (l * big_omega);
    phi = axis == GustAxis::kLongitudinal
              ? s2 * (2 * l / M_PI) / (1 + lo2)
              : s2 * (l / M_PI) * (1 + 3 * lo2) / ((1 + lo2) * (1 + lo2));
  } else {
    const double a2 = (1.339 * l * big_omega) * (1.339 * l * big_omega);
    phi = axis == GustAxis::kLongitudinal
              ? s2 * (2 * l / M_PI) / std::pow(1 + a2, 5.0 / 6.0)
              : s2 * (l / M_PI) * (1 + 8.0 / 3.0 * a2) / std::pow(1 + a2, 11.0 / 6.0);
  }
  return phi / speed_mps;
}

GustFilter DiscretizeGustFilter(TurbulenceForm form, GustAxis axis, double sigma, double scale_m,
                                double speed_mps, double dt_s) {
  if (!(sigma >= 0) || !(scale_m > 0) || !(speed_mps > 0) || !(dt_s > 0)) {
    throw std::invalid_argument("turbulence needs sigma >= 0 and L, V, dt > 0");
  }
  const ShapingFilter s = FilterOf(form, axis);
  const double t = scale_m / speed_mps;
  const int n = static_cast<int>(s.den.size()) - 1;
  // Coefficients of s^i: a_i = den_i T^i, b_i = num_i T^i; made monic by a_n.
  std::vector<double> a(s.den.size()), b(s.num.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = s.den[i] * std::pow(t, static_cast<double>(i));
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = s.num[i] * std::pow(t, static_cast<double>(i));
  const double gain = sigma * std::sqrt(s.k * t / M_PI);
  // Controllable canonical form: x' = F x + e_n w, gust = c x; w white with intensity pi,
  // so that the gust's one-sided spectrum is |H(j omega)|^2 (docs/MODEL.md).
  Matrix van_loan(2 * n);
  for (int i = 0; i + 1 < n; ++i) van_loan(i, i + 1) = -dt_s;  // -F
  for (int j = 0; j < n; ++j) van_loan(n - 1, j) = a[static_cast<std::size_t>(j)] / a.back() * dt_s;
  van_loan(n - 1, 2 * n - 1) = M_PI * dt_s;  // B q B^T in the upper right
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) van_loan(n + i, n + j) = -van_loan(j, i);  // F^T
  }
  const Matrix e = Exponential(van_loan);
  Matrix phi(n), e12(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      phi(i, j) = e(n + j, n + i);  // (E22)^T = e^(F dt)
      e12(i, j) = e(i, n + j);
    }
  }
  Matrix q = Multiply(phi, e12);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) q(i, j) = q(j, i) = 0.5 * (q(i, j) + q(j, i));
  }
  GustFilter f;
  f.order = n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) f.a[static_cast<std::size_t>(i * 3 + j)] = phi(i, j);
  }
  const std::array<double, 9> g = Cholesky(q);
  f.g = g;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    f.c[k] = k < b.size() ? gain * b[k] / a.back() : 0;
  }
  // The rational von Kármán forms integrate to sigma^2 only roughly: scaled so that the
  // discrete gust's variance is sigma^2 exactly, the intensity the user gave (docs/MODEL.md).
  const Matrix p = StationaryCovariance(phi, q);
  double variance = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      variance += f.c[static_cast<std::size_t>(i)] * p(i, j) * f.c[static_cast<std::size_t>(j)];
  }
  if (variance > 0) {
    for (double& c : f.c) c *= sigma / std::sqrt(variance);
  }
  f.stationary_chol = Cholesky(p);
  return f;
}

GustState AdvanceGust(const GustFilter& f, const GustState& x, const GustNormals& n) {
  GustState next{};
  for (int i = 0; i < f.order; ++i) {
    double v = 0;
    for (int j = 0; j < f.order; ++j) {
      v += f.a[static_cast<std::size_t>(i * 3 + j)] * x[static_cast<std::size_t>(j)];
    }
    for (int j = 0; j <= i; ++j) {
      v += f.g[static_cast<std::size_t>(i * 3 + j)] * n[static_cast<std::size_t>(j)];
    }
    next[static_cast<std::size_t>(i)] = v;
  }
  return next;
}

GustState StationaryGust(const GustFilter& f, const GustNormals& n) {
  GustState x{};
  for (int i = 0; i < f.order; ++i) {
    for (int j = 0; j <= i; ++j) {
      x[static_cast<std::size_t>(i)] +=
          f.stationary_chol[static_cast<std::size_t>(i * 3 + j)] * n[static_cast<std::size_t>(j)];
    }
  }
  return x;
}

double GustOf(const GustFilter& f, const GustState& x) {
  double y = 0;
  for (int i = 0; i < f.order; ++i)
    y += f.c[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
  return y;
}

TurbulenceScales LowAltitudeScales(double altitude_m, double w20_mps) {
  constexpr double kFtPerM = 1 / 0.3048;
  const double h_ft = std::clamp(altitude_m * kFtPerM, 10.0, 1000.0);
  const double k = 0.177 + 0.000823 * h_ft;
  TurbulenceScales s;
  s.scale_w_m = h_ft / kFtPerM;
  s.scale_u_m = h_ft / std::pow(k, 1.2) / kFtPerM;
  s.sigma_w_mps = 0.1 * w20_mps;
  s.sigma_u_mps = s.sigma_w_mps / std::pow(k, 0.4);
  return s;
}

double Wind20Of(TurbulenceIntensity intensity) {
  constexpr double kMpsPerKt = 1852.0 / 3600.0;
  switch (intensity) {
    case TurbulenceIntensity::kLight:
      return 15 * kMpsPerKt;
    case TurbulenceIntensity::kModerate:
      return 30 * kMpsPerKt;
    case TurbulenceIntensity::kSevere:
      return 45 * kMpsPerKt;
  }
  return 0;
}

double OneMinusCosineGust(double amplitude_mps, double length_m, double s_m) {
  if (!(s_m >= 0 && s_m <= length_m)) return 0;
  return 0.5 * amplitude_mps * (1 - std::cos(2 * M_PI * s_m / length_m));
}

}  // namespace vtol::sim
