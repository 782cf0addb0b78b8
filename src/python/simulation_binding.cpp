// vtolsim.Simulation: one approach a step at a time, for guidance laws written in Python.
// The state is the log row of the current instant; step(vxc, vzc) flies the caller's command
// in place of the guidance's for one step (sim::Simulation::SetCommand).
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/convert.h"
#include "sim/simulation.h"

namespace vtol::python {

namespace py = pybind11;

namespace {

struct Simulation {
  explicit Simulation(std::shared_ptr<Scene> s)
      : scene(std::move(s)), sim(*scene->model, scene->def) {}
  std::shared_ptr<Scene> scene;
  sim::Simulation sim;
};

bool Step(Simulation& s, std::optional<double> vxc, std::optional<double> vzc) {
  // A failed step ends the run, as it ends vtolsim.run: after a physics engine's failure its
  // world is only fit to be destroyed, and a non-finite state has nowhere to go.
  if (s.sim.fault()) {
    throw py::value_error("step: the simulation has failed (" + s.sim.fault()->reason +
                          "); make a new Simulation");
  }
  if (vxc.has_value() != vzc.has_value()) {
    throw py::value_error("step: give both vxc and vzc (m/s), or neither for the guidance's");
  }
  if (vxc) s.sim.SetCommand(CheckedCommand(*vxc, *vzc, s.sim.state().t_s));
  return s.sim.Step();
}

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         R"doc(One approach a step at a time, for guidance laws of your own.

sim = Simulation(scene); while sim.state["x_m"] < -600: sim.step(vxc, vzc).
The state is the log row of the current instant (a dict of log.csv's columns). step() flies
the scene's guidance for one step, step(vxc, vzc) your command (m/s, V_z positive descending),
within the vehicle's command limits. When to stop is yours; vtolsim.run(scene, guidance=law)
flies a law to the scene's stop and gives its summary.)doc")
      .def(py::init<std::shared_ptr<Scene>>(), py::arg("scene").none(false))
      .def("step", &Step, py::arg("vxc") = py::none(), py::arg("vzc") = py::none(),
           "Advances one step of sim.dt_s; False, with fault set, if the health check or the "
           "physics engine failed: the run has ended, and another step raises ValueError")
      .def_property_readonly(
          "state", [](const Simulation& s) { return RowDict(sim::LogRowOf(s.sim)); },
          "The current instant as a log row: a dict of log.csv's columns")
      .def_property_readonly(
          "t_s", [](const Simulation& s) { return s.sim.state().t_s; }, "Time flown, s")
      .def_property_readonly(
          "steps", [](const Simulation& s) { return s.sim.state().steps; }, "Steps flown")
      .def_property_readonly(
          "on_ground", [](const Simulation& s) { return s.sim.state().touchdown.has_value(); },
          "Whether the gear has met the runway")
      .def_property_readonly(
          "fault",
          [](const Simulation& s) -> py::object {
            if (!s.sim.fault()) return py::none();
            return py::str(s.sim.fault()->reason);
          },
          "Why the last step failed, or None")
      .def_property_readonly(
          "schedule", [](const Simulation& s) { return ScheduleDict(s.sim.guidance().approach); },
          "The approach schedule flown (as Result.schedule), for a law to interpolate")
      .def_property_readonly(
          "scene", [](const Simulation& s) { return s.scene; }, "The Scene flown");
}

}  // namespace vtol::python
