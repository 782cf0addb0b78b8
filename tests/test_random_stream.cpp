// The study's random numbers: Philox4x64-10 against numpy's (an independent implementation),
// the independence of a case's draws from everything else, and each distribution's moments
// against their closed forms, with bounds of five standard errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "base/input_error.h"
#include "base/philox.h"
#include "study/distribution.h"
#include "study/random_stream.h"

namespace vtol::study {
namespace {

using base::Philox4x64;
using base::PhiloxBlock;

// numpy 1.24.2: Philox(key=np.array([k0, k1], dtype=np.uint64), counter=c).random_raw(4)
// encrypts c + 1 (numpy increments first), so its counter 0 is our (1, 0, 0, 0).
TEST(Philox, MatchesNumpysPhilox4x64) {
  EXPECT_EQ(Philox4x64({1, 0, 0, 0}, {0, 0}),
            (PhiloxBlock{0x02f4ba6408e4d89bULL, 0x3dd62b0b9ca8c5b2ULL, 0x1c8667a55d902e79ULL,
                         0x907d7a052fd5b4dcULL}));
  EXPECT_EQ(Philox4x64({2, 2, 3, 4}, {0x0123456789abcdefULL, 0xfedcba9876543210ULL}),
            (PhiloxBlock{0x88e941281d6fe907ULL, 0x5823687dd5272472ULL, 0x246fd1b93a04f59dULL,
                         0x5f18e9daf3d87de6ULL}));
}

TEST(CaseStream, ADrawDependsOnlyOnSeedCaseKeyAndIndex) {
  const CaseStream case417(7, 417);
  const double alone = case417.Uniform(2, 5);
  for (std::uint64_t other = 0; other < 1000; ++other) (void)CaseStream(7, other).Uniform(2, 5);
  EXPECT_EQ(CaseStream(7, 417).Uniform(2, 5), alone);
  EXPECT_NE(CaseStream(8, 417).Uniform(2, 5), alone);
  EXPECT_NE(CaseStream(7, 418).Uniform(2, 5), alone);
  EXPECT_NE(CaseStream(7, 417).Uniform(3, 5), alone);
  EXPECT_NE(CaseStream(7, 417).Uniform(2, 6), alone);
}

constexpr int kCases = 200000;

std::vector<double> Draws(const Distribution& d) {
  ValidateDistribution(d, "test");
  std::vector<double> v;
  for (int i = 0; i < kCases; ++i) v.push_back(Draw(d, CaseStream(11, i), 0));
  return v;
}

double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double Variance(const std::vector<double>& v) {
  const double m = Mean(v);
  double sum = 0;
  for (const double x : v) sum += (x - m) * (x - m);
  return sum / static_cast<double>(v.size() - 1);
}

// Five standard errors of a mean of kCases draws of variance `variance`.
double FiveSe(double variance) {
  return 5 * std::sqrt(variance / kCases);
}

TEST(Distribution, UniformHasItsMeanAndVarianceAndStaysInRange) {
  const auto v = Draws(MakeUniform(-10, 10));
  EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](double x) { return -10 <= x && x < 10; }));
  const double variance = 400.0 / 12;
  EXPECT_NEAR(Mean(v), 0, FiveSe(variance));
  // The sample variance's standard error: sqrt((mu4 - sigma^4) / n), mu4 = 20^4 / 80.
  EXPECT_NEAR(Variance(v), variance, 5 * std::sqrt((160000.0 / 80 - variance * variance) / kCases));
}

TEST(Distribution, NormalHasItsMomentsAndItsOneSigmaFraction) {
  const auto v = Draws(MakeNormal(3, 15));
  EXPECT_NEAR(Mean(v), 3, FiveSe(225));
  EXPECT_NEAR(std::sqrt(Variance(v)), 15, 5 * 15 / std::sqrt(2.0 * kCases));
  const double within = static_cast<double>(std::count_if(
                            v.begin(), v.end(), [](double x) { return std::abs(x - 3) < 15; })) /
                        kCases;
  const double p = std::erf(1 / std::numbers::sqrt2);  // 0.6827
  EXPECT_NEAR(within, p, 5 * std::sqrt(p * (1 - p) / kCases));
}

TEST(Distribution, TruncatedNormalStaysInItsBoundsWithTheTruncatedMean) {
  const double mean = 0, sd = 1, low = -0.5, high = 2;
  const auto v = Draws(MakeTruncatedNormal(mean, sd, low, high));
  EXPECT_TRUE(std::all_of(v.begin(), v.end(), [&](double x) { return low <= x && x <= high; }));
  const auto pdf = [](double z) { return std::exp(-z * z / 2) / std::sqrt(2 * std::numbers::pi); };
  const auto cdf = [](double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); };
  const double kept = cdf(high) - cdf(low);
  const double expected = mean + sd * (pdf(low) - pdf(high)) / kept;
  const double variance =
      1 + (low * pdf(low) - high * pdf(high)) / kept - std::pow((pdf(low) - pdf(high)) / kept, 2);
  EXPECT_NEAR(Mean(v), expected, FiveSe(variance));
  EXPECT_NEAR(Variance(v), variance, 0.02 * variance);
}

TEST(Distribution, ChoiceDrawsEachValueEquallyOften) {
  const Distribution d = MakeChoice({0.8, 1.0, 1.2, 1.4});
  const auto v = Draws(d);
  for (const double value : d.values) {
    const double share = static_cast<double>(std::count(v.begin(), v.end(), value)) / kCases;
    EXPECT_NEAR(share, 0.25, 5 * std::sqrt(0.25 * 0.75 / kCases)) << value;
  }
}

std::string Refusal(const Distribution& d) {
  try {
    ValidateDistribution(d, "\"wind.wx_mps\"");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Distribution, ParametersThatCannotBeDrawnAreRefusedNamingTheKey) {
  EXPECT_EQ(Refusal(MakeNormal(0, -1)), "\"wind.wx_mps\": sd must be >= 0");
  EXPECT_EQ(Refusal(MakeUniform(5, 5)), "\"wind.wx_mps\": low must be below high");
  EXPECT_EQ(Refusal(MakeChoice({})), "\"wind.wx_mps\": a choice needs at least one value");
  EXPECT_NE(Refusal(MakeTruncatedNormal(0, 1, 10, 11)).find("less than 0.1 %"), std::string::npos);
  EXPECT_EQ(Refusal(MakeTruncatedNormal(0, 1, -1, 1)), "");
}

}  // namespace
}  // namespace vtol::study
