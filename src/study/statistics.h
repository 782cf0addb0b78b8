// The statistics a study reports of each output column: pure functions of the values, in
// the order given, so that the same cases give the same bytes however they were flown.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace vtol::study {

// The percentiles stats.json and envelope.csv report.
inline constexpr std::array kReportedPercentiles = {0.1, 1.0, 5.0, 50.0, 95.0, 99.0, 99.9};

// The p-th percentile (0 <= p <= 100) of sorted values: linear between the order statistics
// at rank (n - 1) p / 100 (Hyndman and Fan's type 7, numpy's default). Needs n >= 1.
double PercentileOfSorted(const std::vector<double>& sorted, double p);

struct ColumnStats {
  std::size_t n = 0;
  double mean = 0, min = 0, max = 0;
  std::optional<double> sd;  // the sample standard deviation (n - 1); none below n = 2
  std::array<double, kReportedPercentiles.size()> percentiles{};
};

// The statistics of the finite values (NaN marks an empty field and is left out); none
// when there are none.
std::optional<ColumnStats> Summarize(const std::vector<double>& values);

// The radius about `aim` that holds the fraction p (0..1] of the points: the circular error
// probable, in one dimension the p-quantile of |x - aim|. CEP50 is p = 0.5. NaNs are left
// out; none when there are no points.
std::optional<double> CircularErrorProbable(const std::vector<double>& x, double aim, double p);

}  // namespace vtol::study
