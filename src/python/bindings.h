// What the parts of the Python extension (_vtolsim) share: the scene object Python holds,
// and one function per part that adds its names to the module. The Python package around it
// (python/vtolsim/) gives them their keyword arguments and docstrings.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "guidance/schedule.h"
#include "io/provenance.h"
#include "sim/model.h"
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

// A velocity command from Python, refused (ValueError naming the time) if not finite: a NaN
// would only surface steps later as non-finite loads.
guidance::VelocityCommand CheckedCommand(double vxc_mps, double vzc_mps, double t_s);

void BindScene(pybind11::module_& m);
void BindRun(pybind11::module_& m);
void BindSimulation(pybind11::module_& m);
void BindStudy(pybind11::module_& m);
void BindTools(pybind11::module_& m);

}  // namespace vtol::python
