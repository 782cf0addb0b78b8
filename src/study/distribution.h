// The distributions a study draws a varied key from, each a pure function of a case's
// counter-based stream (random_stream.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "study/random_stream.h"

namespace vtol::study {

struct Distribution {
  enum class Kind { kUniform, kNormal, kTruncatedNormal, kChoice } kind = Kind::kUniform;
  double low = 0, high = 0;    // uniform: [low, high); truncated normal: its bounds
  double mean = 0, sd = 0;     // normal and truncated normal
  std::vector<double> values;  // choice: each equally likely
};

Distribution MakeUniform(double low, double high);
Distribution MakeNormal(double mean, double sd);
Distribution MakeTruncatedNormal(double mean, double sd, double low, double high);
Distribution MakeChoice(std::vector<double> values);

// Throws InputError naming `what` (e.g. the spec's key) when the parameters cannot be drawn
// from: non-finite, sd < 0, low >= high, an empty choice, or a truncation that keeps less
// than 0.1 % of the normal (say uniform instead).
void ValidateDistribution(const Distribution& d, const std::string& what);

// The value of a validated distribution for one case, from the draws of its key.
double Draw(const Distribution& d, const CaseStream& stream, std::uint64_t key_index);

}  // namespace vtol::study
