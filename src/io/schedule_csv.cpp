#include "io/schedule_csv.h"

#include <fmt/format.h>

#include "base/csv.h"

namespace vtol::io {
namespace {

const std::vector<std::string> kColumns = {"x_m",      "zn_m",      "vxcn_mps",
                                           "vzcn_mps", "cvx_per_s", "cvz_per_s"};

}  // namespace

void WriteScheduleCsv(std::ostream& out, const guidance::GuidanceSchedule& schedule) {
  out << fmt::format("{}\n", fmt::join(kColumns, ","));
  for (const guidance::GuidancePoint& p : schedule.points()) {
    out << fmt::format("{},{},{},{},{},{}\n", p.x_m, p.zn_m, p.vxcn_mps, p.vzcn_mps, p.cvx_per_s,
                       p.cvz_per_s);
  }
}

guidance::GuidanceSchedule ReadScheduleCsv(const std::filesystem::path& path) {
  const base::CsvFile csv = base::ReadCsv(path, "schedule file");
  base::RequireHeader(csv, kColumns);
  std::vector<guidance::GuidancePoint> points;
  for (const base::CsvRow& row : csv.rows) {
    auto at = [&](std::size_t c) { return base::ParseNumber(csv, row, c); };
    points.push_back({at(0), at(1), at(2), at(3), at(4), at(5)});
  }
  return guidance::GuidanceSchedule::FromPoints(std::move(points), path);
}

}  // namespace vtol::io
