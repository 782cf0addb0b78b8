#include "study/case_directory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "base/checked_file.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "io/provenance.h"
#include "io/run_outputs.h"
#include "sim/run.h"
#include "study/case_outputs.h"

namespace vtol::study {

namespace fs = std::filesystem;

std::string CaseDirectoryName(std::uint64_t case_index) {
  return fmt::format("case-{:04}", case_index);
}

std::string WriteCaseDirectory(const fs::path& dir, const sim::SimModel& model,
                               const fs::path& data_dir, const StudyInputs& study,
                               const std::string& spec_name, std::uint64_t case_index) {
  const std::vector<CaseValue> values = CaseValues(study.spec, case_index);
  const sim::SceneDef scene = CaseScene(study, values);
  const sim::RunResult result = sim::RunScene(model, scene);
  io::Provenance provenance = io::MakeProvenance(model, data_dir, scene);
  // The command that flies this case again, the same whether a sweep or a merge kept it.
  provenance.command = fmt::format("vtolsim sweep {} --case {}", spec_name, case_index);
  for (const std::string& s : study.settings) provenance.command += " --set " + s;
  fs::create_directories(dir);
  io::WriteRunFiles(dir, model, scene, result, 1, provenance);
  const std::string row = CaseRow(case_index, values, sim::ToString(result.status), &result);
  base::WriteWholeFile(dir / "case.csv",
                       fmt::format("{}\n", fmt::join(CasesCsvColumns(study.spec), ",")) + row);
  return row;
}

void CheckWorstColumn(const std::string& column) {
  const auto& outputs = OutputColumns();
  if (column == kOutcomeColumn ||
      std::find(outputs.begin(), outputs.end(), column) == outputs.end()) {
    std::string names;
    for (const std::string& c : outputs) {
      if (c != kOutcomeColumn) names += (names.empty() ? "" : ", ") + c;
    }
    throw InputError(fmt::format("--by {}: not a numeric output of cases.csv ({})",
                                 base::QuotedExcerpt(column), names));
  }
}

std::vector<std::uint64_t> WorstCases(const base::ColumnTable& cases, const WorstPolicy& policy) {
  const std::vector<double>& ids = cases.Numbers("case");
  const std::vector<std::string>& status = cases.Texts("status");
  const std::vector<double>& value = cases.Numbers(policy.by);
  struct Ranked {
    bool failed_first;
    double magnitude;
    std::uint64_t id;
  };
  std::vector<Ranked> ranked;
  for (std::size_t r = 0; r < cases.rows; ++r) {
    const std::optional<sim::RunStatus> flown = sim::RunStatusNamed(status[r]);
    if (!flown) continue;  // "invalid", "error": not flown
    const bool succeeded = sim::Succeeded(*flown);
    const auto id = static_cast<std::uint64_t>(ids[r]);
    if (std::isfinite(value[r])) {
      ranked.push_back({false, std::abs(value[r]), id});
    } else if (!succeeded) {
      ranked.push_back({true, 0, id});
    }
  }
  const auto worse = [](const Ranked& a, const Ranked& b) {
    if (a.failed_first != b.failed_first) return a.failed_first;
    if (a.magnitude != b.magnitude) return a.magnitude > b.magnitude;
    return a.id < b.id;
  };
  const std::size_t keep = std::min<std::size_t>(ranked.size(), policy.count);
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(keep),
                    ranked.end(), worse);
  std::vector<std::uint64_t> worst;
  for (std::size_t k = 0; k < keep; ++k) worst.push_back(ranked[k].id);
  return worst;
}

void WriteWorstCases(const fs::path& dir, const sim::SimModel& model, const fs::path& data_dir,
                     const StudyInputs& study, const std::string& spec_name,
                     const base::ColumnTable& cases, const WorstPolicy& policy) {
  const std::vector<std::uint64_t> worst = WorstCases(cases, policy);
  const fs::path root = dir / "worst";
  fs::create_directories(root);
  const std::vector<double>& by = cases.Numbers(policy.by);
  const std::vector<std::string>& status = cases.Texts("status");
  std::string index = fmt::format("rank,case,status,{}\n", policy.by);
  for (std::size_t k = 0; k < worst.size(); ++k) {
    // Rows are in case order in a whole study's cases.csv: row i is case i.
    const auto row = static_cast<std::size_t>(worst[k]);
    const double v = by[row];
    index += fmt::format("{},{},{},{}\n", k + 1, worst[k], status[row],
                         std::isfinite(v) ? fmt::format("{}", v) : "");
    WriteCaseDirectory(root / CaseDirectoryName(worst[k]), model, data_dir, study, spec_name,
                       worst[k]);
  }
  base::WriteWholeFile(root / "worst.csv", index);
}

}  // namespace vtol::study
