#include "tables/trim_table.h"

#include <algorithm>
#include <numeric>

#include "base/csv.h"
#include "base/input_error.h"
#include "base/units.h"
#include "tables/breakpoints.h"

namespace vtol::tables {
namespace {

// The columns of tables/table_b*.csv, in the report's row order and units.
const std::vector<std::string> kColumns = {"rate_of_descent [ft/min]",
                                           "forward_velocity [kts]",
                                           "theta_o [deg]",
                                           "de_o [in]",
                                           "dc_o [in]",
                                           "f [lb/hr]",
                                           "Xu/m [(ft/s^2)/(ft/s)]",
                                           "Xw/m [(ft/s^2)/(ft/s)]",
                                           "Xq/m [(ft/s^2)/(rad/s)]",
                                           "Xde/m [(ft/s^2)/in]",
                                           "Xdc/m [(ft/s^2)/in]",
                                           "Zu/m [(ft/s^2)/(ft/s)]",
                                           "Zw/m [(ft/s^2)/(ft/s)]",
                                           "Zq/m [(ft/s^2)/(rad/s)]",
                                           "Zde/m [(ft/s^2)/in]",
                                           "Zdc/m [(ft/s^2)/in]",
                                           "Mu/Iyy [(rad/s^2)/(ft/s)]",
                                           "Mw/Iyy [(rad/s^2)/(ft/s)]",
                                           "Mq/Iyy [(rad/s^2)/(rad/s)]",
                                           "Mde/Iyy [(rad/s^2)/in]",
                                           "Mdc/Iyy [(rad/s^2)/in]"};

// Table B-V conversions of one force row (X/m or Z/m): ft -> m where feet remain after
// cancelling, in -> cm for the stick.
Derivatives ForceRowToSi(const double* v) {
  using namespace units;
  return {v[0], v[1], v[2] * kMetresPerFoot, v[3] * kMetresPerFoot / kCmPerInch,
          v[4] * kMetresPerFoot / kCmPerInch};
}

// M/Iyy: per ft/s -> per m/s, per in -> per cm.
Derivatives MomentRowToSi(const double* v) {
  using namespace units;
  return {v[0] * kFeetPerMetre, v[1] * kFeetPerMetre, v[2], v[3] / kCmPerInch, v[4] / kCmPerInch};
}

Derivatives Blend(const Derivatives& a, const Derivatives& b, double t) {
  return {Lerp(a.u, b.u, t), Lerp(a.w, b.w, t), Lerp(a.q, b.q, t), Lerp(a.de, b.de, t),
          Lerp(a.dc, b.dc, t)};
}

struct FileRows {
  double descent_rate_mps = 0;
  std::vector<double> speeds_mps;
  std::vector<TrimPoint> points;
};

FileRows LoadOneRateOfDescent(const std::filesystem::path& path) {
  using namespace units;
  const base::CsvFile csv = base::ReadCsv(path, "table file");
  base::RequireHeader(csv, kColumns);
  FileRows out;
  for (const base::CsvRow& row : csv.rows) {
    std::array<double, 21> v{};
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = base::ParseNumber(csv, row, c);
    const double rod_mps = v[0] * kMpsPerFpm;
    if (&row == &csv.rows.front()) {
      out.descent_rate_mps = rod_mps;
    } else if (rod_mps != out.descent_rate_mps) {
      throw InputError(path, row.line, "every row must have the same rate of descent");
    }
    out.speeds_mps.push_back(v[1] * kMpsPerKnot);
    TrimPoint p;
    p.theta_o_rad = v[2] * kRadPerDeg;
    p.de_o_cm = v[3] * kCmPerInch;
    p.dc_o_cm = v[4] * kCmPerInch;
    p.fuel_flow_kgps = v[5] * kKgpsPerLbph;
    p.x_per_m = ForceRowToSi(&v[6]);
    p.z_per_m = ForceRowToSi(&v[11]);
    p.m_per_iyy = MomentRowToSi(&v[16]);
    out.points.push_back(p);
  }
  RequireIncreasing(out.speeds_mps, path, "forward_velocity");
  return out;
}

}  // namespace

TrimPoint Blend(const TrimPoint& a, const TrimPoint& b, double t) {
  TrimPoint p;
  p.theta_o_rad = Lerp(a.theta_o_rad, b.theta_o_rad, t);
  p.de_o_cm = Lerp(a.de_o_cm, b.de_o_cm, t);
  p.dc_o_cm = Lerp(a.dc_o_cm, b.dc_o_cm, t);
  p.fuel_flow_kgps = Lerp(a.fuel_flow_kgps, b.fuel_flow_kgps, t);
  p.x_per_m = Blend(a.x_per_m, b.x_per_m, t);
  p.z_per_m = Blend(a.z_per_m, b.z_per_m, t);
  p.m_per_iyy = Blend(a.m_per_iyy, b.m_per_iyy, t);
  return p;
}

TrimTable TrimTable::Load(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) throw InputError("no trim table files given");
  std::vector<FileRows> all;
  for (const auto& file : files) all.push_back(LoadOneRateOfDescent(file));
  std::sort(all.begin(), all.end(), [](const FileRows& a, const FileRows& b) {
    return a.descent_rate_mps < b.descent_rate_mps;
  });
  TrimTable table;
  table.speeds_mps_ = all.front().speeds_mps;
  for (std::size_t j = 0; j < all.size(); ++j) {
    if (all[j].speeds_mps != table.speeds_mps_) {
      throw InputError(files[j], 0, "forward speeds differ from the other trim tables'");
    }
    table.descent_rates_mps_.push_back(all[j].descent_rate_mps);
    table.points_.insert(table.points_.end(), all[j].points.begin(), all[j].points.end());
  }
  RequireIncreasing(table.descent_rates_mps_, files.front(),
                    "rate_of_descent (two trim files hold the same rate)");
  return table;
}

TrimLookup TrimTable::Lookup(double vx_mps, double vz_mps) const {
  const Bracket s = FindBracket(speeds_mps_, vx_mps);
  const Bracket r = FindBracket(descent_rates_mps_, vz_mps);
  const std::size_t s_hi = std::min(s.lower + 1, speeds_mps_.size() - 1);
  const std::size_t r_hi = std::min(r.lower + 1, descent_rates_mps_.size() - 1);
  const TrimPoint low = Blend(At(s.lower, r.lower), At(s_hi, r.lower), s.fraction);
  const TrimPoint high = Blend(At(s.lower, r_hi), At(s_hi, r_hi), s.fraction);
  return {Blend(low, high, r.fraction), s.clamped || r.clamped};
}

}  // namespace vtol::tables
