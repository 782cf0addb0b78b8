#include "study/distribution.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "base/input_error.h"

namespace vtol::study {
namespace {

// The standard normal's distribution function.
double Phi(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

// Box-Muller on draws (j, j + 1) of the key's stream.
double StandardNormal(const CaseStream& s, std::uint64_t key_index, std::uint64_t j) {
  const double radius = std::sqrt(-2.0 * std::log(s.UniformOpenZero(key_index, j)));
  return radius * std::cos(2.0 * std::numbers::pi * s.Uniform(key_index, j + 1));
}

// A truncation keeping at least this much of the normal is drawn by rejection in at most
// kMaxTries tries except with probability (1 - 1e-3)^1e5 = e^-100.
constexpr double kMinKeptProbability = 1e-3;
constexpr std::uint64_t kMaxTries = 100000;

}  // namespace

Distribution MakeUniform(double low, double high) {
  Distribution d;
  d.kind = Distribution::Kind::kUniform;
  d.low = low;
  d.high = high;
  return d;
}

Distribution MakeNormal(double mean, double sd) {
  Distribution d;
  d.kind = Distribution::Kind::kNormal;
  d.mean = mean;
  d.sd = sd;
  return d;
}

Distribution MakeTruncatedNormal(double mean, double sd, double low, double high) {
  Distribution d = MakeNormal(mean, sd);
  d.kind = Distribution::Kind::kTruncatedNormal;
  d.low = low;
  d.high = high;
  return d;
}

Distribution MakeChoice(std::vector<double> values) {
  Distribution d;
  d.kind = Distribution::Kind::kChoice;
  d.values = std::move(values);
  return d;
}

void ValidateDistribution(const Distribution& d, const std::string& what) {
  const auto fail = [&](const std::string& why) { throw InputError(what + ": " + why); };
  using Kind = Distribution::Kind;
  if (d.kind == Kind::kChoice) {
    if (d.values.empty()) fail("a choice needs at least one value");
    for (const double v : d.values) {
      if (!std::isfinite(v)) fail("every value of a choice must be finite");
    }
    return;
  }
  if (d.kind == Kind::kNormal || d.kind == Kind::kTruncatedNormal) {
    if (!std::isfinite(d.mean) || !std::isfinite(d.sd)) fail("mean and sd must be finite");
    if (d.sd < 0) fail("sd must be >= 0");
  }
  if (d.kind == Kind::kUniform || d.kind == Kind::kTruncatedNormal) {
    if (!std::isfinite(d.low) || !std::isfinite(d.high)) fail("low and high must be finite");
    if (!(d.low < d.high)) fail("low must be below high");
  }
  if (d.kind == Kind::kTruncatedNormal) {
    const bool keeps_mean = d.low <= d.mean && d.mean <= d.high;
    const double kept = d.sd > 0 ? Phi((d.high - d.mean) / d.sd) - Phi((d.low - d.mean) / d.sd)
                                 : (keeps_mean ? 1.0 : 0.0);
    if (kept < kMinKeptProbability) {
      fail(
          "the truncation keeps less than 0.1 % of the normal; a uniform on [low, high] says "
          "what is meant");
    }
  }
}

double Draw(const Distribution& d, const CaseStream& s, std::uint64_t key_index) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
      return d.low + (d.high - d.low) * s.Uniform(key_index, 0);
    case Distribution::Kind::kNormal:
      return d.mean + d.sd * StandardNormal(s, key_index, 0);
    case Distribution::Kind::kTruncatedNormal:
      // Rejection: the normal's draws in order until one lies within the bounds, so the
      // value stays a function of the case's stream alone.
      for (std::uint64_t t = 0; t < kMaxTries; ++t) {
        const double v = d.mean + d.sd * StandardNormal(s, key_index, 2 * t);
        if (d.low <= v && v <= d.high) return v;
      }
      throw std::runtime_error("truncated normal: no draw within the bounds");
    case Distribution::Kind::kChoice: {
      const auto n = d.values.size();
      const auto i = static_cast<std::size_t>(s.Uniform(key_index, 0) * static_cast<double>(n));
      return d.values[std::min(i, n - 1)];
    }
  }
  return 0;
}

}  // namespace vtol::study
