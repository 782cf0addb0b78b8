// The commands without a run of their own, as functions: Table 4, the synthesized gains, a
// trim look-up, and a study (sweep) written to its directory as `vtolsim sweep` writes it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "base/checked_file.h"
#include "base/output_set.h"
#include "base/units.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "python/bindings.h"
#include "sim/batch.h"
#include "sim/guidance_setup.h"
#include "study/run_study.h"
#include "study/study_record.h"
#include "study/study_results.h"

namespace vtol::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

py::dict ErrorsDict(const sim::TerminalErrors& e) {
  py::dict d;
  d["dh_m"] = e.dh_m;
  d["dvx_mps"] = e.dvx_mps;
  d["dvz_mps"] = e.dvz_mps;
  return d;
}

// A row per Table 4 scene of data_dir/scenes: the report's terminal errors and ours.
py::list Table4(const std::string& data_dir, const std::vector<std::string>& settings, int jobs) {
  const std::vector<sim::SceneDef> scenes =
      io::LoadReportScenes(fs::path(data_dir) / "scenes", settings);
  const sim::SimModel model = io::LoadDefaultModel(data_dir);
  std::vector<sim::RunResult> results;
  {
    py::gil_scoped_release release;
    results = sim::RunScenes(model, scenes, jobs);
  }
  py::list rows;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const sim::RunResult& r = results[i];
    py::dict row;
    row["run"] = scenes[i].report_run;
    row["scene"] = scenes[i].name;
    row["status"] = sim::ToString(r.status);
    const py::dict ours = ErrorsDict(r.terminal.errors), report = ErrorsDict(*scenes[i].expect);
    for (const char* key : {"dh_m", "dvx_mps", "dvz_mps"}) {
      row[key] = r.passed_stop_x ? ours[key] : py::float_(NAN);
      row[py::str("report_{}").format(key)] = report[key];
    }
    rows.append(row);
  }
  return rows;
}

// Eq. (14)'s gains along the scene's approach (its nominal, its weights), every metre.
py::dict Gains(const std::shared_ptr<Scene>& scene) {
  const guidance::NominalTrajectory nominal(scene->def.nominal);
  const auto samples =
      sim::SynthesizeApproachGains(nominal, sim::SceneWeights(*scene->model, scene->def));
  const auto column = [&](double guidance::RangeGainSample::*field) {
    py::array_t<double> a(static_cast<py::ssize_t>(samples.size()));
    double* out = a.mutable_data();
    for (const auto& s : samples) *out++ = s.*field;
    return a;
  };
  py::dict d;
  d["x_m"] = column(&guidance::RangeGainSample::x_m);
  d["c_vx_per_s"] = column(&guidance::RangeGainSample::cvx_per_s);
  d["c_vz_per_s"] = column(&guidance::RangeGainSample::cvz_per_s);
  d["table3"] = scene->model->has_stored_guidance ? py::object(ScheduleDict(scene->model->schedule))
                                                  : py::object(py::none());
  return d;
}

py::dict DerivativesDict(const tables::Derivatives& d) {
  py::dict out;
  out["u"] = d.u;
  out["w"] = d.w;
  out["q"] = d.q;
  out["de"] = d.de;
  out["dc"] = d.dc;
  return out;
}

// The trim of the scene's vehicle at (V_x, V_z) from Tables B-II..B-IV.
py::dict Trim(const std::shared_ptr<Scene>& scene, double vx_mps, double vz_mps) {
  const tables::TrimLookup look = scene->model->trim.Lookup(vx_mps, vz_mps);
  py::dict d;
  d["vx_mps"] = vx_mps;
  d["vz_mps"] = vz_mps;
  d["theta_o_deg"] = look.trim.theta_o_rad * units::kDegPerRad;
  d["de_o_cm"] = look.trim.de_o_cm;
  d["dc_o_cm"] = look.trim.dc_o_cm;
  d["fuel_flow_kgps"] = look.trim.fuel_flow_kgps;
  d["x_per_m"] = DerivativesDict(look.trim.x_per_m);
  d["z_per_m"] = DerivativesDict(look.trim.z_per_m);
  d["m_per_iyy"] = DerivativesDict(look.trim.m_per_iyy);
  d["outside"] = look.outside;
  return d;
}

// `vtolsim sweep SPEC --out DIR --no-plots`: the study's files in DIR (an output set, as the
// command's), with progress(done, total) called from the flying thread after each batch.
py::dict Sweep(const std::string& spec_path, const std::vector<std::string>& settings,
               const std::string& data_dir, const std::string& out_dir, int jobs, bool force,
               py::object progress) {
  const study::StudyInputs study =
      study::PrepareStudy(data_dir, study::LoadStudySpec(spec_path), settings);
  study::StudyRecord record = study::ThisBuild(study.model, data_dir);
  record.spec_name = fs::path(spec_path).filename().string();
  record.settings = settings;
  record.cases = study::CaseCount(study.spec);
  base::OutputSet out(out_dir, "sweep", base::Placement::kOwnDirectory, {force});
  study::WriteStudyDescription(out.staging(), base::ReadWholeFile(spec_path, "study spec"),
                               study.base_text, record);
  study::StudyCounts counts;
  {
    py::gil_scoped_release release;
    counts = study::RunStudy(study.model, study, study::Shard{}, out.staging(), jobs,
                             [&](std::uint64_t done, const study::StudyCounts& so_far) {
                               py::gil_scoped_acquire gil;
                               // Ctrl-C stops the study between batches (nothing is kept).
                               if (PyErr_CheckSignals() != 0) throw py::error_already_set();
                               if (!progress.is_none()) progress(done, so_far.cases);
                             });
    study::WriteStudyResults(out.staging(), study.model, data_dir, study, record);
  }
  out.Commit();
  py::dict d;
  d["cases"] = counts.cases;
  d["failed"] = counts.failed;
  d["by_status"] = counts.by_status;
  d["refusals"] = counts.refusals;
  return d;
}

}  // namespace

void BindTools(py::module_& m) {
  m.def("table4", &Table4, py::arg("data_dir"), py::arg("settings"), py::arg("jobs"));
  m.def("gains", &Gains, py::arg("scene"));
  m.def("trim", &Trim, py::arg("scene"), py::arg("vx_mps"), py::arg("vz_mps"));
  m.def("sweep", &Sweep, py::arg("spec"), py::arg("settings"), py::arg("data_dir"), py::arg("out"),
        py::arg("jobs"), py::arg("force"), py::arg("progress"));
}

}  // namespace vtol::python
