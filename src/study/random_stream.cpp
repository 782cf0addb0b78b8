#include "study/random_stream.h"

namespace vtol::study {

double CaseStream::Uniform(std::uint64_t key_index, std::uint64_t j) const {
  return base::UnitInterval(base::Philox4x64({j, key_index, 0, 0}, key_)[0]);
}

double CaseStream::UniformOpenZero(std::uint64_t key_index, std::uint64_t j) const {
  return base::UnitIntervalOpenZero(base::Philox4x64({j, key_index, 0, 0}, key_)[0]);
}

}  // namespace vtol::study
