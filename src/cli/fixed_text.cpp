#include "cli/fixed_text.h"

#include <fmt/core.h>

#include <cmath>

namespace vtol::cli {

std::string FixedText(double value, int decimals, bool plus_sign) {
  const std::string text = fmt::format("{:.{}f}", std::abs(value), decimals);
  // Zero as printed, whatever the value: the text decides, so that a value just below half
  // the last place and fmt's rounding of it cannot disagree.
  if (!std::isfinite(value) || text.find_first_not_of("0.") != std::string::npos) {
    return plus_sign ? fmt::format("{:+.{}f}", value, decimals)
                     : fmt::format("{:.{}f}", value, decimals);
  }
  return text;
}

}  // namespace vtol::cli
