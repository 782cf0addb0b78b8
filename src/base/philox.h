// Philox4x64-10 (Salmon et al., "Parallel random numbers: as easy as 1, 2, 3", SC11), the
// counter-based generator numpy offers as numpy.random.Philox: a 256-bit counter encrypted
// under a 128-bit key. Draw n of a stream is a pure function of (key, n), so a study's case
// (study/random_stream.h) and a run's turbulence draw the same numbers however many threads,
// shards or other runs there are.
#pragma once

#include <array>
#include <cstdint>

namespace vtol::base {

using PhiloxBlock = std::array<std::uint64_t, 4>;
using PhiloxKey = std::array<std::uint64_t, 2>;

PhiloxBlock Philox4x64(PhiloxBlock counter, PhiloxKey key);

// A word's top 53 bits as a double in [0, 1), and in (0, 1] (for logarithms).
double UnitInterval(std::uint64_t word);
double UnitIntervalOpenZero(std::uint64_t word);

// Four independent standard normal draws from one block (Box-Muller on its words in pairs):
// a pure function of (counter, key), as the block is.
std::array<double, 4> StandardNormals(PhiloxBlock counter, PhiloxKey key);

}  // namespace vtol::base
