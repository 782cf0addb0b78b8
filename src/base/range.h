// A closed or open interval a value must lie in: the ranges of scene and vehicle keys.
#pragma once

#include <sstream>
#include <string>

namespace vtol::base {

struct Range {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string Text() const {  // "[0.5, 1.5]", "(0, 0.1]"
    std::ostringstream s;
    s << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    return s.str();
  }
};

constexpr Range Closed(double lo, double hi) {
  return {lo, hi, false, false};
}
constexpr Range OpenClosed(double lo, double hi) {
  return {lo, hi, true, false};
}
constexpr Range ClosedOpen(double lo, double hi) {
  return {lo, hi, false, true};
}

}  // namespace vtol::base
