// The tiny pure core of every table look-up: find where a value falls among increasing
// breakpoints. Beyond either end the look-up clamps to the end value and says so.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace vtol::tables {

struct Bracket {
  std::size_t lower = 0;  // index of the breakpoint at or below the value
  double fraction = 0;    // in [0, 1]: weight of breakpoint lower + 1
  bool clamped = false;   // the value lay outside [first, last] and was clamped
};

// Binary search; requires at least one breakpoint, strictly increasing.
Bracket FindBracket(std::span<const double> breakpoints, double value);

// Throws InputError naming `file` and `what` unless the breakpoints strictly increase.
void RequireIncreasing(std::span<const double> breakpoints, const std::filesystem::path& file,
                       const std::string& what);

inline double Lerp(double a, double b, double t) {
  return a + (b - a) * t;
}

}  // namespace vtol::tables
