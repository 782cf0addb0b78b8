#include "study/study_statistics.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "base/checked_file.h"
#include "study/case_outputs.h"
#include "study/statistics.h"

namespace vtol::study {
namespace {

nlohmann::ordered_json Number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json StatsJson(const std::optional<ColumnStats>& s) {
  nlohmann::ordered_json j;
  j["n"] = s ? s->n : 0;
  if (!s) return j;
  j["mean"] = Number(s->mean);
  j["sd"] = s->sd ? Number(*s->sd) : nullptr;
  j["min"] = Number(s->min);
  j["max"] = Number(s->max);
  j["mean_minus_3sd"] = s->sd ? Number(s->mean - 3 * *s->sd) : nullptr;
  j["mean_plus_3sd"] = s->sd ? Number(s->mean + 3 * *s->sd) : nullptr;
  nlohmann::ordered_json p;
  for (std::size_t i = 0; i < kReportedPercentiles.size(); ++i) {
    p[fmt::format("{}", kReportedPercentiles[i])] = Number(s->percentiles[i]);
  }
  j["percentiles"] = p;
  return j;
}

nlohmann::ordered_json Counts(const std::vector<std::string>& values) {
  std::map<std::string, std::uint64_t> counts;
  for (const std::string& v : values) {
    if (!v.empty()) ++counts[v];
  }
  return counts;
}

}  // namespace

base::ColumnTable ReadCases(const std::filesystem::path& cases_csv) {
  return base::ReadColumnTable(cases_csv, {"status", kOutcomeColumn});
}

void WriteStudyStats(const std::filesystem::path& dir, const base::ColumnTable& cases) {
  nlohmann::ordered_json j;
  j["cases"] = cases.rows;
  j["status"] = Counts(cases.Texts("status"));
  j[kOutcomeColumn] = Counts(cases.Texts(kOutcomeColumn));
  nlohmann::ordered_json columns;
  for (std::size_t c = 0; c < cases.names.size(); ++c) {
    if (cases.is_text[c] || cases.names[c] == "case") continue;
    columns[cases.names[c]] = StatsJson(Summarize(cases.numbers[c]));
  }
  j["columns"] = columns;
  // The touchdown point against the aim, x = 0 (the spot the nominal lands on).
  const std::vector<double>& x = cases.Numbers("touchdown.x_m");
  nlohmann::ordered_json cep;
  cep["aim_x_m"] = 0.0;
  const auto cep50 = CircularErrorProbable(x, 0.0, 0.5);
  const auto cep95 = CircularErrorProbable(x, 0.0, 0.95);
  cep["cep50_m"] = cep50 ? Number(*cep50) : nullptr;
  cep["cep95_m"] = cep95 ? Number(*cep95) : nullptr;
  j["touchdown.cep"] = cep;
  base::WriteWholeFile(dir / "stats.json", j.dump(2) + "\n");
}

void WriteEnvelope(const std::filesystem::path& dir, const StudyInputs& study) {
  const guidance::GuidanceSchedule& schedule = study.base_schedule;
  std::vector<std::string> header = {"x_m", "hn_m", "vxn_mps", "vzn_mps", "n"};
  for (const char* error : kStationErrors) {
    for (const char* s : {"mean", "sd", "min"}) header.push_back(fmt::format("{}.{}", error, s));
    for (const double p : kReportedPercentiles) header.push_back(fmt::format("{}.p{}", error, p));
    header.push_back(fmt::format("{}.max", error));
  }
  std::string text = fmt::format("{}\n", fmt::join(header, ","));
  const auto field = [](std::optional<double> v) {
    return v && std::isfinite(*v) ? fmt::format(",{}", *v) : std::string(",");
  };
  // stations.csv is case, then three errors per station: read a few stations' columns at a
  // time, so that memory stays that of 32 stations however finely they are spaced.
  constexpr std::size_t kStationsAPass = 32;
  const std::size_t errors = kStationErrors.size();
  for (std::size_t first = 0; first < study.stations_m.size(); first += kStationsAPass) {
    const std::size_t last = std::min(study.stations_m.size(), first + kStationsAPass);
    const base::ColumnTable samples = base::ReadColumnTable(
        dir / "stations.csv", {}, std::pair{1 + errors * first, 1 + errors * last});
    for (std::size_t s = first; s < last; ++s) {
      const double x = study.stations_m[s];
      const guidance::GuidancePoint n = schedule.At(x);
      std::size_t count = 0;
      std::string bands;
      for (std::size_t e = 0; e < errors; ++e) {
        const auto stats = Summarize(samples.numbers[1 + errors * s + e]);
        count = std::max(count, stats ? stats->n : 0);
        bands += field(stats ? std::optional(stats->mean) : std::nullopt);
        bands += field(stats ? stats->sd : std::nullopt);
        bands += field(stats ? std::optional(stats->min) : std::nullopt);
        for (std::size_t p = 0; p < kReportedPercentiles.size(); ++p) {
          bands += field(stats ? std::optional(stats->percentiles[p]) : std::nullopt);
        }
        bands += field(stats ? std::optional(stats->max) : std::nullopt);
      }
      text +=
          fmt::format("{},{},{},{},{}", x, -n.zn_m, n.vxcn_mps, n.vzcn_mps, count) + bands + "\n";
    }
  }
  base::WriteWholeFile(dir / "envelope.csv", text);
}

}  // namespace vtol::study
