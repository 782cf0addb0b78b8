// vtolsim.run and vtolsim.Result: a whole run flown with the GIL released, its log as numpy
// arrays, its summary the dict summary.json holds.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <map>

#include "base/log_schema.h"
#include "base/output_set.h"
#include "io/run_outputs.h"
#include "python/bindings.h"
#include "sim/batch.h"
#include "sim/simulation.h"

namespace vtol::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

py::object JsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// A column of the log as a numpy array.
template <typename Field>
py::array_t<double> Column(const std::vector<sim::LogRow>& log, Field field) {
  py::array_t<double> a(static_cast<py::ssize_t>(log.size()));
  double* out = a.mutable_data();
  for (const sim::LogRow& row : log) *out++ = row.*field;
  return a;
}

py::dict LogDict(const std::vector<sim::LogRow>& log) {
  py::dict d;
#define VTOL_PY_COLUMN(name) d[#name] = Column(log, &sim::LogRow::name);
  VTOL_LOG_NUMBER_COLUMNS(VTOL_PY_COLUMN)
#undef VTOL_PY_COLUMN
  // The phases are literals: one Python str each.
  std::map<const char*, py::str> names;
  py::list phases(log.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    auto [it, fresh] = names.try_emplace(log[i].phase);
    if (fresh) it->second = py::str(log[i].phase);
    phases[i] = it->second;
  }
  d["phase"] = py::module_::import("numpy").attr("array")(phases);
  return d;
}

// One run's outcome, with the scene it was flown from.
struct Result {
  std::shared_ptr<Scene> scene;
  sim::RunResult run;
  nlohmann::json summary;
  py::object log_cache;  // LogDict(run.log), made when first asked for
};

// A guidance law of Python's: law(state) -> (vxc_mps, vzc_mps) or None, state the log row.
sim::CommandLaw PythonLaw(py::handle law) {
  return [law](const sim::Simulation& s) -> std::optional<guidance::VelocityCommand> {
    py::gil_scoped_acquire gil;
    const py::object out = law(RowDict(sim::LogRowOf(s)));
    if (out.is_none()) return std::nullopt;
    const auto [vxc, vzc] = out.cast<std::pair<double, double>>();
    return guidance::VelocityCommand{vxc, vzc};
  };
}

std::shared_ptr<Result> MakeResult(std::shared_ptr<Scene> scene, sim::RunResult run) {
  auto r = std::make_shared<Result>();
  r->summary = io::MakeSummary(scene->def, run);
  r->summary["provenance"] = io::ToJson(scene->provenance);
  r->scene = std::move(scene);
  r->run = std::move(run);
  return r;
}

std::shared_ptr<Result> Run(std::shared_ptr<Scene> scene, py::object law, bool keep_log) {
  sim::RunOptions options;
  options.keep_log = keep_log;
  if (!law.is_none()) options.command_law = PythonLaw(law);
  sim::RunResult run;
  {
    py::gil_scoped_release release;
    run = sim::RunScene(*scene->model, scene->def, options);
  }
  return MakeResult(std::move(scene), std::move(run));
}

// Scenes flown on `jobs` threads (sim::RunScenes); each flies its own model.
std::vector<std::shared_ptr<Result>> RunMany(const std::vector<std::shared_ptr<Scene>>& scenes,
                                             int jobs, bool keep_log) {
  std::vector<sim::RunResult> runs(scenes.size());
  {
    py::gil_scoped_release release;
    sim::RunOptions options;
    options.keep_log = keep_log;
    std::vector<const sim::SimModel*> models;
    std::vector<sim::SceneDef> defs;
    for (const auto& s : scenes) {
      models.push_back(s->model.get());
      defs.push_back(s->def);
    }
    runs = sim::RunScenes(models, defs, jobs, options);
  }
  std::vector<std::shared_ptr<Result>> results;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    results.push_back(MakeResult(scenes[i], std::move(runs[i])));
  }
  return results;
}

py::object TerminalOf(const Result& r) {
  if (!r.run.passed_stop_x) return py::none();
  return JsonToPython(r.summary["terminal"]);
}

fs::path Write(const Result& r, const fs::path& dir, int log_every, bool force) {
  base::OutputSet out(dir, "run", base::Placement::kOwnDirectory, {force});
  for (const std::string& file : io::RunFileNames()) out.Stage(file);
  io::WriteRunFiles(out.staging(), *r.scene->model, r.scene->def, r.run, log_every,
                    r.scene->provenance);
  out.Commit();
  return dir;
}

}  // namespace

py::dict RowDict(const sim::LogRow& row) {
  py::dict d;
#define VTOL_PY_FIELD(name) d[#name] = row.name;
  VTOL_LOG_NUMBER_COLUMNS(VTOL_PY_FIELD)
#undef VTOL_PY_FIELD
  d["phase"] = row.phase;
  return d;
}

py::dict ScheduleDict(const guidance::GuidanceSchedule& schedule) {
  const auto& points = schedule.points();
  py::dict d;
  const auto column = [&](const char* name, double guidance::GuidancePoint::*field) {
    py::array_t<double> a(static_cast<py::ssize_t>(points.size()));
    double* out = a.mutable_data();
    for (const auto& p : points) *out++ = p.*field;
    d[name] = a;
  };
  column("x_m", &guidance::GuidancePoint::x_m);
  column("zn_m", &guidance::GuidancePoint::zn_m);
  column("vxcn_mps", &guidance::GuidancePoint::vxcn_mps);
  column("vzcn_mps", &guidance::GuidancePoint::vzcn_mps);
  column("cvx_per_s", &guidance::GuidancePoint::cvx_per_s);
  column("cvz_per_s", &guidance::GuidancePoint::cvz_per_s);
  return d;
}

// The benchmark's baseline (tests/bench/bench_python.py): seconds of `repeats` runs of the
// scene in C++ alone, nothing made for Python.
double TimeNativeRuns(const std::shared_ptr<Scene>& scene, int repeats) {
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) sim::RunScene(*scene->model, scene->def);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BindRun(py::module_& m) {
  py::class_<Result, std::shared_ptr<Result>>(
      m, "Result", "One run's outcome (vtolsim.run): its status, summary and log")
      .def_property_readonly(
          "status", [](const Result& r) { return sim::ToString(r.run.status); },
          "reached-stop, landed, hard-landing, crashed, diverged, ground-impact, left-envelope "
          "or timeout")
      .def_property_readonly(
          "succeeded", [](const Result& r) { return sim::Succeeded(r.run.status); },
          "reached-stop or landed")
      .def_property_readonly(
          "reason", [](const Result& r) { return r.run.reason; },
          "Why it ended so (the fault, the landing limits exceeded), or ''")
      .def_property_readonly(
          "summary", [](const Result& r) { return JsonToPython(r.summary); },
          "summary.json as a dict (docs/OUTPUTS.md)")
      .def_property_readonly("terminal", &TerminalOf,
                             "The state and the errors dh_m, dvx_mps, dvz_mps at the stop range, "
                             "or None if the run did not reach it")
      .def_property_readonly(
          "warnings", [](const Result& r) { return r.run.warnings; },
          "What the run's numbers should be read with")
      .def_property_readonly(
          "steps", [](const Result& r) { return r.run.steps; }, "Steps flown")
      .def_property_readonly(
          "scene", [](const Result& r) { return r.scene; }, "The Scene flown")
      .def_property_readonly(
          "schedule", [](const Result& r) { return ScheduleDict(r.run.schedule); },
          "The approach schedule flown (Table 3 or synthesized): x_m, zn_m, vxcn_mps, vzcn_mps, "
          "cvx_per_s, cvz_per_s as numpy arrays")
      .def_property_readonly(
          "log",
          [](Result& r) -> py::object {
            if (!r.log_cache) r.log_cache = LogDict(r.run.log);
            return r.log_cache;
          },
          "The log: a numpy array per log.csv column (docs/OUTPUTS.md), the phase as str")
      .def("write", &Write, py::arg("dir"), py::arg("log_every") = 1, py::arg("force") = false,
           "Writes log.csv, summary.json, scene.toml and schedule.csv into dir as vtolsim run "
           "does: a new or empty directory, or one vtolsim wrote. A file of yours in the way is "
           "a FileExistsError (force: replace it; nothing is ever deleted). Returns dir.");
  m.def("run", &Run, py::arg("scene"), py::arg("guidance") = py::none(),
        py::arg("keep_log") = true);
  m.def("time_native_runs", &TimeNativeRuns, py::arg("scene"), py::arg("repeats"));
  m.def("run_many", &RunMany, py::arg("scenes"), py::arg("jobs") = 0, py::arg("keep_log") = true);
}

}  // namespace vtol::python
