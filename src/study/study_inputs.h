// What every case of a study is flown from: the spec, the base scene's text and the --set
// settings, read and checked once, and the envelope's range stations.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "sim/model.h"
#include "sim/scene.h"
#include "study/spec.h"

namespace vtol::study {

struct StudyInputs {
  StudySpec spec;
  std::string base_text;                     // the base scene file, as read
  std::vector<std::string> settings;         // --set, applied to the base before a case's values
  sim::SceneDef base;                        // base_text with the settings
  sim::SimModel model;                       // the base's vehicle, with its settings
  guidance::GuidanceSchedule base_schedule;  // the base's approach: the envelope's nominal
  std::vector<double> stations_m;            // envelope stations (case_outputs.h)
};

// Reads spec.base and checks it with `settings`, and loads its vehicle from data_dir: a bad
// base is the study's error (InputError), not every case's.
StudyInputs PrepareStudy(const std::filesystem::path& data_dir, StudySpec spec,
                         std::vector<std::string> settings);

// A case's scene: the base with the settings, then the case's values (CaseValues). Throws
// InputError when the scene reader refuses them (a draw outside its key's range).
sim::SceneDef CaseScene(const StudyInputs& study, const std::vector<CaseValue>& values);

}  // namespace vtol::study
