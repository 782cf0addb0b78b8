#include "base/philox.h"

#include <cmath>

namespace vtol::base {
namespace {

// The constants of Random123's philox4x64: the multipliers and the Weyl key increments.
constexpr std::uint64_t kM0 = 0xD2E7470EE14C6C93ULL, kM1 = 0xCA5A826395121157ULL;
constexpr std::uint64_t kW0 = 0x9E3779B97F4A7C15ULL, kW1 = 0xBB67AE8584CAA73BULL;

// GCC's and Clang's 128-bit integer (an extension, hence __extension__) for the 64 x 64 ->
// 128-bit products Philox is built on.
__extension__ using Uint128 = unsigned __int128;

void MulHiLo(std::uint64_t a, std::uint64_t b, std::uint64_t& hi, std::uint64_t& lo) {
  const Uint128 product = static_cast<Uint128>(a) * b;
  hi = static_cast<std::uint64_t>(product >> 64);
  lo = static_cast<std::uint64_t>(product);
}

constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;

}  // namespace

PhiloxBlock Philox4x64(PhiloxBlock c, PhiloxKey k) {
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += kW0;
      k[1] += kW1;
    }
    std::uint64_t hi0, lo0, hi1, lo1;
    MulHiLo(kM0, c[0], hi0, lo0);
    MulHiLo(kM1, c[2], hi1, lo1);
    c = {hi1 ^ c[1] ^ k[0], lo1, hi0 ^ c[3] ^ k[1], lo0};
  }
  return c;
}

double UnitInterval(std::uint64_t word) {
  return static_cast<double>(word >> 11) * kTwoToMinus53;
}

double UnitIntervalOpenZero(std::uint64_t word) {
  return static_cast<double>((word >> 11) + 1) * kTwoToMinus53;
}

std::array<double, 4> StandardNormals(PhiloxBlock counter, PhiloxKey key) {
  const PhiloxBlock w = Philox4x64(counter, key);
  std::array<double, 4> n{};
  for (std::size_t i = 0; i < 4; i += 2) {
    const double r = std::sqrt(-2 * std::log(UnitIntervalOpenZero(w[i])));
    const double angle = 2 * M_PI * UnitInterval(w[i + 1]);
    n[i] = r * std::cos(angle);
    n[i + 1] = r * std::sin(angle);
  }
  return n;
}

}  // namespace vtol::base
