// vtolsim.run, run_many and vtolsim.Result: whole runs flown with the GIL released, a log as
// numpy arrays, a summary as the dict summary.json holds.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "base/output_set.h"
#include "io/run_outputs.h"
#include "python/bindings.h"
#include "python/convert.h"
#include "sim/batch.h"
#include "sim/simulation.h"

namespace vtol::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

// One run's outcome, with the scene it was flown from.
struct Result {
  std::shared_ptr<Scene> scene;
  sim::RunResult run;
  bool kept_log = true;
  nlohmann::json summary;
  py::object log_cache;  // LogDict(run.log), made when first asked for
};

// A guidance law of Python's: law(state) -> (vxc_mps, vzc_mps) or None, state the log row of
// the instant with the built-in guidance's command in it. The law is a handle, not an object:
// the std::function holding it is copied and destroyed while the GIL is released, and the
// caller's reference keeps the law alive for the run.
sim::CommandLaw PythonLaw(py::handle law) {
  return [law](const sim::Simulation& s) -> std::optional<guidance::VelocityCommand> {
    py::gil_scoped_acquire gil;
    const py::object out = law(RowDict(sim::LogRowOf(s)));
    if (out.is_none()) return std::nullopt;
    std::pair<double, double> command;
    try {
      command = out.cast<std::pair<double, double>>();
    } catch (const py::cast_error&) {
      throw py::type_error("the guidance law must return (vxc_mps, vzc_mps) or None, not " +
                           std::string(py::repr(out)));
    }
    return CheckedCommand(command.first, command.second, s.state().t_s);
  };
}

std::shared_ptr<Result> MakeResult(std::shared_ptr<Scene> scene, sim::RunResult run,
                                   bool kept_log) {
  auto r = std::make_shared<Result>();
  r->summary = io::MakeSummary(scene->def, run);
  r->summary["provenance"] = io::ToJson(scene->provenance);
  r->scene = std::move(scene);
  r->run = std::move(run);
  r->kept_log = kept_log;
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
  return MakeResult(std::move(scene), std::move(run), keep_log);
}

// The scenes flown on `jobs` threads (sim::RunScenes), a few batches of them at a time so
// that Ctrl-C stops the list between two.
std::vector<std::shared_ptr<Result>> RunMany(const std::vector<std::shared_ptr<Scene>>& scenes,
                                             int jobs, bool keep_log) {
  for (const auto& s : scenes) {
    if (!s) throw py::type_error("run_many: every item must be a Scene, not None");
  }
  const sim::RunOptions options = keep_log ? sim::RunOptions{} : sim::WithoutLog();
  const std::size_t batch = 4 * static_cast<std::size_t>(std::max(1, jobs > 0 ? jobs : 8));
  std::vector<std::shared_ptr<Result>> results;
  for (std::size_t first = 0; first < scenes.size(); first += batch) {
    const std::size_t end = std::min(scenes.size(), first + batch);
    std::vector<const sim::SimModel*> models;
    std::vector<sim::SceneDef> defs;
    for (std::size_t i = first; i < end; ++i) {
      models.push_back(scenes[i]->model.get());
      defs.push_back(scenes[i]->def);
    }
    std::vector<sim::RunResult> runs;
    {
      py::gil_scoped_release release;
      runs = sim::RunScenes(models, defs, jobs, options);
    }
    for (std::size_t i = first; i < end; ++i) {
      results.push_back(MakeResult(scenes[i], std::move(runs[i - first]), keep_log));
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return results;
}

py::object SectionOf(const Result& r, const char* key) {
  if (!r.summary.contains(key) || r.summary[key].is_null()) return py::none();
  return JsonToPython(r.summary[key]);
}

fs::path Write(const Result& r, const fs::path& dir, int log_every, bool force) {
  if (!r.kept_log) {
    throw py::value_error(
        "write: this run kept no log (run(..., keep_log=False)); fly it again "
        "with its log to write its files");
  }
  base::OutputSet out(dir, "run", base::Placement::kOwnDirectory, {force});
  for (const std::string& file : io::RunFileNames()) out.Stage(file);
  io::WriteRunFiles(out.staging(), *r.scene->model, r.scene->def, r.run, log_every,
                    r.scene->provenance);
  out.Commit();
  return dir;
}

std::string Repr(const Result& r) {
  std::string text = "<vtolsim.Result " + r.scene->def.name + ": " + sim::ToString(r.run.status);
  if (r.run.passed_stop_x) {
    const sim::TerminalErrors& e = r.run.terminal.errors;
    text += py::str(", dh {:+.3f} m, dVx {:+.3f} m/s, dVz {:+.3f} m/s")
                .format(e.dh_m, e.dvx_mps, e.dvz_mps)
                .cast<std::string>();
  }
  return text + ">";
}

// The benchmark's baseline (tests/bench/bench_python.py): seconds of `repeats` runs of the
// scene in C++ alone, nothing made for Python.
double TimeNativeRuns(const std::shared_ptr<Scene>& scene, int repeats) {
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) sim::RunScene(*scene->model, scene->def);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

guidance::VelocityCommand CheckedCommand(double vxc_mps, double vzc_mps, double t_s) {
  if (!std::isfinite(vxc_mps) || !std::isfinite(vzc_mps)) {
    throw py::value_error(py::str("the guidance command at t = {:.2f} s is not finite: ({}, {})")
                              .format(t_s, vxc_mps, vzc_mps)
                              .cast<std::string>());
  }
  return {vxc_mps, vzc_mps};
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
          "summary.json as a dict (docs/OUTPUTS.md), a new one each time")
      .def_property_readonly(
          "terminal", [](const Result& r) { return SectionOf(r, "terminal"); },
          "The state and the errors dh_m, dvx_mps, dvz_mps at the stop range, or None if the "
          "run did not reach it")
      .def_property_readonly(
          "touchdown", [](const Result& r) { return SectionOf(r, "touchdown"); },
          "The landing (contact, gear, outcome) of a run flown to touchdown, or None")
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
          "The log: a read-only numpy array per log.csv column (docs/OUTPUTS.md), the phase an "
          "array of str; empty if the run kept none")
      .def("write", &Write, py::arg("dir"), py::arg("log_every") = 1, py::arg("force") = false,
           "Writes log.csv, summary.json, scene.toml and schedule.csv into dir as vtolsim run "
           "does: a new or empty directory, or one vtolsim wrote. A file of yours in the way is "
           "a FileExistsError (force: replace it; nothing is ever deleted). Returns dir.")
      .def("__repr__", &Repr);
  m.def("run", &Run, py::arg("scene").none(false), py::arg("guidance") = py::none(),
        py::arg("keep_log") = true);
  m.def("_time_native_runs", &TimeNativeRuns, py::arg("scene").none(false), py::arg("repeats"));
  m.def("run_many", &RunMany, py::arg("scenes"), py::arg("jobs") = 0, py::arg("keep_log") = true);
}

}  // namespace vtol::python
