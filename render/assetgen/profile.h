// A piecewise-linear profile y(x) through key points, used to shape lofted hulls.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

namespace vtol::assetgen {

class Profile {
 public:
  // Key points in any order of x; evaluation clamps outside their range.
  explicit Profile(std::vector<std::pair<float, float>> points) : points_(std::move(points)) {
    std::sort(points_.begin(), points_.end());
  }
  float operator()(float x) const {
    if (x <= points_.front().first) return points_.front().second;
    if (x >= points_.back().first) return points_.back().second;
    const auto hi = std::lower_bound(points_.begin(), points_.end(), std::make_pair(x, -1e30f));
    const auto lo = hi - 1;
    const float w = (x - lo->first) / (hi->first - lo->first);
    return lo->second + w * (hi->second - lo->second);
  }

 private:
  std::vector<std::pair<float, float>> points_;
};

}  // namespace vtol::assetgen
