// The statistics of a study against closed forms on synthetic data: percentiles of evenly
// spaced values, the moments of a known sample, the CEP of points spread evenly about the
// aim.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "study/statistics.h"

namespace vtol::test {
namespace {

using study::CircularErrorProbable;
using study::kReportedPercentiles;
using study::PercentileOfSorted;
using study::Summarize;

// 0, 1, ..., n - 1: the p-th percentile (linear between order statistics) is p (n - 1) / 100.
TEST(StudyStatistics, PercentilesOfEvenlySpacedValuesAreLinearInP) {
  std::vector<double> v;
  for (int i = 0; i < 1001; ++i) v.push_back(i);
  for (const double p : {0.0, 0.1, 1.0, 5.0, 37.5, 50.0, 95.0, 99.9, 100.0}) {
    EXPECT_NEAR(PercentileOfSorted(v, p), p * 10, 1e-9) << p;
  }
  // Between order statistics: numpy.percentile([1, 2, 3, 4], 25) = 1.75.
  EXPECT_DOUBLE_EQ(PercentileOfSorted({1, 2, 3, 4}, 25), 1.75);
  EXPECT_DOUBLE_EQ(PercentileOfSorted({7}, 99.9), 7);
}

TEST(StudyStatistics, MomentsOfAKnownSampleLeaveOutEmptyFields) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squared deviations 32, sample sd sqrt(32 / 7).
  const auto s = Summarize({9, 2, nan, 4, 4, 4, 5, 5, 7});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 8u);
  EXPECT_DOUBLE_EQ(s->mean, 5);
  ASSERT_TRUE(s->sd);
  EXPECT_DOUBLE_EQ(*s->sd, std::sqrt(32.0 / 7.0));
  EXPECT_EQ(s->min, 2);
  EXPECT_EQ(s->max, 9);
  ASSERT_EQ(kReportedPercentiles[3], 50.0);
  EXPECT_DOUBLE_EQ(s->percentiles[3], 4.5);  // the median of an even count
  // The mean of a large offset stays exact, and one value has no sd.
  const auto offset = Summarize({1e9 + 1, 1e9 + 2, 1e9 + 3});
  EXPECT_DOUBLE_EQ(*offset->sd, 1.0);
  EXPECT_FALSE(Summarize({3})->sd);
  EXPECT_FALSE(Summarize({nan, nan}));
}

// Points evenly spread over [-a, a] about the aim: the fraction p lies within p a of it.
TEST(StudyStatistics, TheCepOfPointsSpreadEvenlyAboutTheAimIsThatFractionOfTheirSpread) {
  constexpr double kAim = -12.5, kHalfWidth = 40;
  constexpr int kPoints = 20001;
  std::vector<double> x;
  for (int i = 0; i < kPoints; ++i)
    x.push_back(kAim - kHalfWidth + 2 * kHalfWidth * i / (kPoints - 1));
  x.push_back(std::numeric_limits<double>::quiet_NaN());  // a case without a touchdown
  EXPECT_NEAR(*CircularErrorProbable(x, kAim, 0.5), 0.5 * kHalfWidth, 1e-2);
  EXPECT_NEAR(*CircularErrorProbable(x, kAim, 0.95), 0.95 * kHalfWidth, 1e-2);
  // Against another aim the radius grows by the offset for points all on one side.
  EXPECT_DOUBLE_EQ(*CircularErrorProbable({10, 11, 12}, 0, 0.5), 11);
  EXPECT_FALSE(CircularErrorProbable({}, 0, 0.5));
}

}  // namespace
}  // namespace vtol::test
