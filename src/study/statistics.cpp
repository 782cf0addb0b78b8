#include "study/statistics.h"

#include <algorithm>
#include <cmath>

namespace vtol::study {

double PercentileOfSorted(const std::vector<double>& sorted, double p) {
  const double rank = static_cast<double>(sorted.size() - 1) * p / 100.0;
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double f = rank - static_cast<double>(below);
  return sorted[below] + (sorted[above] - sorted[below]) * f;
}

std::optional<ColumnStats> Summarize(const std::vector<double>& values) {
  std::vector<double> sorted;
  sorted.reserve(values.size());
  for (const double v : values) {
    if (std::isfinite(v)) sorted.push_back(v);
  }
  if (sorted.empty()) return std::nullopt;
  ColumnStats s;
  s.n = sorted.size();
  // Two passes in case order: the mean, then the squared deviations from it, which keeps
  // the sd exact to rounding however large the mean is against the spread.
  double sum = 0;
  for (const double v : sorted) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n >= 2) {
    double squares = 0;
    for (const double v : sorted) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  }
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  for (std::size_t i = 0; i < kReportedPercentiles.size(); ++i) {
    s.percentiles[i] = PercentileOfSorted(sorted, kReportedPercentiles[i]);
  }
  return s;
}

std::optional<double> CircularErrorProbable(const std::vector<double>& x, double aim, double p) {
  std::vector<double> miss;
  for (const double v : x) {
    if (std::isfinite(v)) miss.push_back(std::abs(v - aim));
  }
  if (miss.empty()) return std::nullopt;
  std::sort(miss.begin(), miss.end());
  return PercentileOfSorted(miss, 100.0 * p);
}

}  // namespace vtol::study
