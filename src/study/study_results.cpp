#include "study/study_results.h"

#include "study/case_directory.h"
#include "study/study_statistics.h"

namespace vtol::study {

void WriteStudyResults(const std::filesystem::path& dir, const sim::SimModel& model,
                       const std::filesystem::path& data_dir, const StudyInputs& study,
                       const StudyRecord& record) {
  const base::ColumnTable cases = ReadCases(dir / "cases.csv");
  WriteStudyStats(dir, cases);
  WriteEnvelope(dir, study);
  if (record.keep_worst && record.keep_worst->count > 0) {
    WriteWorstCases(dir, model, data_dir, study, record.spec_name, cases, *record.keep_worst);
  }
}

}  // namespace vtol::study
