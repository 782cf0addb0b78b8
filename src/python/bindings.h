// What the parts of the Python extension (_vtolsim) share: the scene object Python holds,
// and one function per part that adds its names to the module. The Python package around it
// (python/vtolsim/) gives them their keyword arguments and docstrings.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/provenance.h"
#include "sim/model.h"
#include "sim/run.h"
#include "sim/scene.h"

namespace vtol::python {

// A scene as the reader checked it, with the model it flies (its vehicle and the scene's
// settings over it) and its provenance: loaded once, flown any number of times, from any
// thread (all of it is constant).
struct Scene {
  sim::SceneDef def;
  std::shared_ptr<const sim::SimModel> model;
  std::filesystem::path data_dir;
  io::Provenance provenance;
  std::string text;                   // the scene file's text ("" for a scene of keys alone)
  std::filesystem::path origin;       // the file, or "<keys>"
  std::vector<std::string> settings;  // KEY=VALUE over the text
};

// Reads `text` (from `origin`) with `settings` over it, as the scene reader does.
std::shared_ptr<Scene> MakeScene(const std::string& text, const std::filesystem::path& origin,
                                 const std::vector<std::string>& settings,
                                 const std::filesystem::path& data_dir);

// A log row as Python sees it: a dict of every log.csv column, the phase a str.
pybind11::dict RowDict(const sim::LogRow& row);

// The approach schedule flown, a numpy array per quantity of guidance::GuidancePoint.
pybind11::dict ScheduleDict(const guidance::GuidanceSchedule& schedule);

void BindScene(pybind11::module_& m);
void BindRun(pybind11::module_& m);
void BindSimulation(pybind11::module_& m);
void BindTools(pybind11::module_& m);

}  // namespace vtol::python
