// What every case of a study is flown from: the spec, the base scene's text and the --set
// settings, read and checked once, and the envelope's range stations.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/scene.h"
#include "study/spec.h"

namespace vtol::study {

struct StudyInputs {
  StudySpec spec;
  std::string base_text;              // the base scene file, as read
  std::vector<std::string> settings;  // --set, applied to the base before a case's values
  sim::SceneDef base;                 // base_text with the settings
  std::vector<double> stations_m;     // envelope stations (case_outputs.h)
};

// Reads spec.base and checks it with `settings`: a bad base is the study's error (InputError),
// not every case's.
StudyInputs PrepareStudy(const sim::SimModel& model, StudySpec spec,
                         std::vector<std::string> settings);

// Case i's scene: the base with the settings, then the case's values. Throws InputError when
// the scene reader refuses them (a draw outside its key's range).
sim::SceneDef CaseScene(const StudyInputs& study, std::uint64_t case_index);

}  // namespace vtol::study
