// The random numbers of a study, counter-based: draw j of varied key k in case i is a pure
// function of (seed, i, k, j), so a case's values do not depend on how many threads, shards
// or other cases there are, nor on their order: Philox4x64-10 (base/philox.h) with key
// (seed, i) and counter (j, k, 0, 0).
#pragma once

#include <cstdint>

#include "base/philox.h"

namespace vtol::study {

// The draws of one case: for each varied key (by its index in the spec) a stream of
// doubles.
class CaseStream {
 public:
  CaseStream(std::uint64_t seed, std::uint64_t case_index) : key_{seed, case_index} {}

  // Uniform on [0, 1): the top 53 bits of draw j's first word, times 2^-53.
  double Uniform(std::uint64_t key_index, std::uint64_t j) const;
  // Uniform on (0, 1]: for logarithms.
  double UniformOpenZero(std::uint64_t key_index, std::uint64_t j) const;

 private:
  base::PhiloxKey key_;
};

}  // namespace vtol::study
