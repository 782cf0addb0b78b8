#include "guidance/schedule.h"

#include "base/csv.h"
#include "tables/breakpoints.h"

namespace vtol::guidance {

GuidanceSchedule GuidanceSchedule::LoadTable3(const std::filesystem::path& path) {
  const base::CsvFile csv = base::ReadCsv(path, "table file");
  base::RequireHeader(csv,
                      {"x [m]", "z_n [m]", "Vxcn [m/s]", "Vzcn [m/s]", "C_Vx [1/s]", "C_Vz [1/s]"});
  std::vector<GuidancePoint> points;
  for (const base::CsvRow& row : csv.rows) {
    auto num = [&](std::size_t c) { return base::ParseNumber(csv, row, c); };
    points.push_back({num(0), num(1), num(2), num(3), num(4), num(5)});
  }
  return FromPoints(std::move(points), path);
}

GuidanceSchedule GuidanceSchedule::FromPoints(std::vector<GuidancePoint> points,
                                              const std::filesystem::path& origin) {
  GuidanceSchedule s;
  for (const GuidancePoint& p : points) s.ranges_m_.push_back(p.x_m);
  tables::RequireIncreasing(s.ranges_m_, origin, "range x");
  s.points_ = std::move(points);
  return s;
}

GuidancePoint GuidanceSchedule::At(double x_m) const {
  const tables::Bracket b = tables::FindBracket(ranges_m_, x_m);
  const GuidancePoint& lo = points_[b.lower];
  const GuidancePoint& hi = points_[std::min(b.lower + 1, points_.size() - 1)];
  using tables::Lerp;
  const double t = b.fraction;
  return {x_m,
          Lerp(lo.zn_m, hi.zn_m, t),
          Lerp(lo.vxcn_mps, hi.vxcn_mps, t),
          Lerp(lo.vzcn_mps, hi.vzcn_mps, t),
          Lerp(lo.cvx_per_s, hi.cvx_per_s, t),
          Lerp(lo.cvz_per_s, hi.cvz_per_s, t)};
}

}  // namespace vtol::guidance
