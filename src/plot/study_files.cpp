#include "plot/study_files.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "io/toml_text.h"

namespace vtol::plot {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const fs::path& path, const char* what) {
  const std::string text = base::ReadWholeFile(path, what);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

std::optional<double> OptionalNumber(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<double>();
}

void ReadStats(const fs::path& path, StudyFiles& study) {
  const nlohmann::json j = ReadJson(path, "study statistics");
  try {
    for (const auto& [column, s] : j.at("columns").items()) {
      study.stats[column] = {s.at("n").get<std::size_t>(), OptionalNumber(s, "mean"),
                             OptionalNumber(s, "sd"), OptionalNumber(s, "mean_minus_3sd"),
                             OptionalNumber(s, "mean_plus_3sd")};
    }
    const nlohmann::json& cep = j.at("touchdown.cep");
    study.cep = {cep.value("aim_x_m", 0.0), OptionalNumber(cep, "cep50_m"),
                 OptionalNumber(cep, "cep95_m")};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not a study's stats.json: ") + e.what());
  }
}

// The grid keys and runs of spec.toml; the spec was checked when the study was flown.
void ReadSpec(const fs::path& path, StudyFiles& study) {
  const toml::table spec = io::ParseTomlText(base::ReadWholeFile(path, "study spec"), path);
  if (const auto runs = spec["runs"].value<std::int64_t>(); runs && *runs > 0) {
    study.runs = static_cast<std::uint64_t>(*runs);
  }
  const toml::table* grid = spec["grid"].as_table();
  if (!grid) return;
  for (const std::string& column : study.cases_csv.names) {
    if (grid->contains(column)) study.grid_keys.push_back(column);
  }
}

}  // namespace

bool IsStudyDirectory(const fs::path& dir) {
  return fs::exists(dir / "study.json") && fs::exists(dir / "cases.csv");
}

StudyFiles ReadStudyFiles(const fs::path& dir) {
  StudyFiles study;
  const nlohmann::json record = ReadJson(dir / "study.json", "study record");
  try {
    study.spec_name = record.at("spec_name").get<std::string>();
    study.cases = record.at("cases").get<std::uint64_t>();
    if (record.contains("shard")) {
      // A shard has rows but no statistics: its figures would be of a part of the study.
      throw InputError(dir, 0,
                       fmt::format("is shard {}/{} of a study: plot the merged study (vtolsim "
                                   "merge OUT SHARD_DIR...)",
                                   record["shard"].at("index").get<std::uint64_t>(),
                                   record["shard"].at("count").get<std::uint64_t>()));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(dir / "study.json", 0, std::string("not a study record: ") + e.what());
  }
  study.cases_csv = base::ReadColumnTable(dir / "cases.csv", {"status", "touchdown.outcome"});
  ReadStats(dir / "stats.json", study);
  if (fs::exists(dir / "envelope.csv")) {
    study.envelope = base::ReadColumnTable(dir / "envelope.csv", {});
  }
  ReadSpec(dir / "spec.toml", study);
  return study;
}

}  // namespace vtol::plot
