#include "analysis/loop_margins.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace vtol::analysis {
namespace {

using Complex = std::complex<double>;

// An open-loop pole counts as unstable above this real part [1/s]: a structural zero (the
// altitude datum) computes as +-1e-17.
constexpr double kUnstable_per_s = 1e-9;

std::vector<double> LogGrid(double w_min, double w_max, int points) {
  std::vector<double> w;
  const double a = std::log(w_min), b = std::log(w_max);
  for (int i = 0; i < points; ++i) {
    w.push_back(std::exp(a + (b - a) * i / std::max(1, points - 1)));
  }
  return w;
}

// The root of f between w_lo and w_hi (f changes sign there), bisected in log w.
double Bisect(const std::function<double(double)>& f, double w_lo, double w_hi) {
  double f_lo = f(w_lo);
  for (int i = 0; i < 60; ++i) {
    const double w = std::sqrt(w_lo * w_hi);
    const double fw = f(w);
    if ((fw < 0) == (f_lo < 0)) {
      w_lo = w;
      f_lo = fw;
    } else {
      w_hi = w;
    }
  }
  return std::sqrt(w_lo * w_hi);
}

double Degrees(double rad) {
  return rad * 180 / std::numbers::pi;
}

std::optional<Crossover> Smallest(const std::vector<Crossover>& c) {
  if (c.empty()) return std::nullopt;
  return *std::min_element(c.begin(), c.end(), [](const Crossover& a, const Crossover& b) {
    return std::abs(a.margin) < std::abs(b.margin);
  });
}

}  // namespace

Complex ReturnRatio(const LinearModel& m, double w_radps) {
  const auto n = m.a.rows();
  const Eigen::MatrixXcd jw_minus_a =
      Complex(0, w_radps) * Eigen::MatrixXcd::Identity(n, n) - m.a.cast<Complex>();
  const Eigen::VectorXcd x = jw_minus_a.partialPivLu().solve(m.b.col(0).cast<Complex>());
  return -((m.c.row(0).cast<Complex>() * x)(0) + m.d(0, 0));
}

FrequencyResponse ComputeFrequencyResponse(const LinearModel& m, double w_min_radps,
                                           double w_max_radps, int points) {
  FrequencyResponse r;
  r.w_radps = LogGrid(w_min_radps, w_max_radps, points);
  double previous = 0;
  for (std::size_t i = 0; i < r.w_radps.size(); ++i) {
    const Complex l = ReturnRatio(m, r.w_radps[i]);
    r.magnitude_db.push_back(20 * std::log10(std::abs(l)));
    double phase = Degrees(std::arg(l));
    if (i == 0) {
      if (phase > 0) phase -= 360;
    } else {
      phase += 360 * std::round((previous - phase) / 360);
    }
    r.phase_deg.push_back(phase);
    previous = phase;
  }
  return r;
}

std::optional<Crossover> LoopMargins::gain_margin() const {
  return Smallest(phase_crossovers);
}

std::optional<Crossover> LoopMargins::phase_margin() const {
  return Smallest(gain_crossovers);
}

LoopMargins ComputeMargins(const LinearModel& m, double w_min_radps, double w_max_radps,
                           int points) {
  LoopMargins out;
  const Eigen::VectorXcd poles = m.a.eigenvalues();
  out.unstable_open_loop_poles = static_cast<int>(std::count_if(
      poles.begin(), poles.end(), [](const Complex& p) { return p.real() > kUnstable_per_s; }));
  auto log_magnitude = [&](double w) { return std::log(std::abs(ReturnRatio(m, w))); };
  auto imaginary = [&](double w) { return ReturnRatio(m, w).imag(); };
  // At w = 0 (a loop without integrators): L real, a crossover if negative.
  const Eigen::FullPivLU<Eigen::MatrixXd> a_lu(m.a);
  if (a_lu.isInvertible()) {
    const double l0 = ((m.c * a_lu.solve(m.b)) - m.d)(0, 0);  // -G(0) = C A^-1 B - D
    if (l0 < 0) out.phase_crossovers.push_back({0, -20 * std::log10(-l0)});
  }
  const std::vector<double> grid = LogGrid(w_min_radps, w_max_radps, points);
  std::vector<Complex> l;
  for (double w : grid) l.push_back(ReturnRatio(m, w));
  for (std::size_t i = 1; i < grid.size(); ++i) {
    if ((std::abs(l[i - 1]) < 1) != (std::abs(l[i]) < 1)) {
      const double w = Bisect(log_magnitude, grid[i - 1], grid[i]);
      double pm = 180 + Degrees(std::arg(ReturnRatio(m, w)));
      if (pm > 180) pm -= 360;
      out.gain_crossovers.push_back({w, pm});
    }
    if ((l[i - 1].imag() < 0) != (l[i].imag() < 0)) {
      const double w = Bisect(imaginary, grid[i - 1], grid[i]);
      const Complex at = ReturnRatio(m, w);
      if (at.real() < 0) out.phase_crossovers.push_back({w, -20 * std::log10(std::abs(at))});
    }
  }
  return out;
}

}  // namespace vtol::analysis
