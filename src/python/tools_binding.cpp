// The commands without a run of their own, as functions: Table 4, the synthesized gains and a
// trim look-up.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "base/units.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "python/bindings.h"
#include "python/convert.h"
#include "sim/batch.h"
#include "sim/guidance_setup.h"

namespace vtol::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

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
    const sim::TerminalErrors& ours = r.terminal.errors;
    const sim::TerminalErrors& report = *scenes[i].expect;
    const double none = NAN;  // the run did not reach the start-flare range
    row["dh_m"] = r.passed_stop_x ? ours.dh_m : none;
    row["dvx_mps"] = r.passed_stop_x ? ours.dvx_mps : none;
    row["dvz_mps"] = r.passed_stop_x ? ours.dvz_mps : none;
    row["report_dh_m"] = report.dh_m;
    row["report_dvx_mps"] = report.dvx_mps;
    row["report_dvz_mps"] = report.dvz_mps;
    rows.append(row);
  }
  return rows;
}

// Eq. (14)'s gains along the scene's approach (its nominal, its weights), every metre.
py::dict Gains(const std::shared_ptr<Scene>& scene) {
  const guidance::NominalTrajectory nominal(scene->def.nominal);
  const auto samples =
      sim::SynthesizeApproachGains(nominal, sim::SceneWeights(*scene->model, scene->def));
  using G = guidance::RangeGainSample;
  py::dict d;
  d["x_m"] = FieldColumn(samples, &G::x_m);
  d["c_vx_per_s"] = FieldColumn(samples, &G::cvx_per_s);
  d["c_vz_per_s"] = FieldColumn(samples, &G::cvz_per_s);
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

}  // namespace

void BindTools(py::module_& m) {
  m.def("table4", &Table4, py::arg("data_dir"), py::arg("settings"), py::arg("jobs"));
  m.def("gains", &Gains, py::arg("scene").none(false));
  m.def("trim", &Trim, py::arg("scene").none(false), py::arg("vx_mps"), py::arg("vz_mps"));
}

}  // namespace vtol::python
