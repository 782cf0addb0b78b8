#include "study/study_inputs.h"

#include "base/checked_file.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "sim/guidance_setup.h"
#include "study/case_outputs.h"

namespace vtol::study {

StudyInputs PrepareStudy(const std::filesystem::path& data_dir, StudySpec spec,
                         std::vector<std::string> settings) {
  StudyInputs s;
  s.base_text = base::ReadWholeFile(spec.base, "base scene");
  s.base = io::ParseScene(s.base_text, spec.base, settings);
  s.model = io::LoadSceneModel(data_dir, s.base);
  s.base_schedule = sim::BuildGuidance(s.model, s.base).approach;
  s.stations_m = EnvelopeStations(s.base_schedule, s.base, spec.envelope_step_m);
  s.spec = std::move(spec);
  s.settings = std::move(settings);
  return s;
}

sim::SceneDef CaseScene(const StudyInputs& study, const std::vector<CaseValue>& values) {
  std::vector<std::string> all = study.settings;
  for (const std::string& s : CaseSettings(values)) all.push_back(s);
  return io::ParseScene(study.base_text, study.spec.base, all);
}

}  // namespace vtol::study
