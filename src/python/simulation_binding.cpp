// vtolsim.Simulation: one approach a step at a time, for guidance laws written in Python.
// The state is the log row of the current instant; step(vxc, vzc) flies the caller's command
// in place of the guidance's for one step (sim::Simulation::SetCommand).
#include <pybind11/stl.h>

#include "python/bindings.h"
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
  if (vxc.has_value() != vzc.has_value()) {
    throw py::value_error("step: give both vxc and vzc (m/s), or neither for the guidance's");
  }
  if (vxc) s.sim.SetCommand(guidance::VelocityCommand{*vxc, *vzc});
  return s.sim.Step();
}

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<std::shared_ptr<Scene>>(), py::arg("scene"))
      .def("step", &Step, py::arg("vxc") = py::none(), py::arg("vzc") = py::none())
      .def_property_readonly("state",
                             [](const Simulation& s) { return RowDict(sim::LogRowOf(s.sim)); })
      .def_property_readonly("t_s", [](const Simulation& s) { return s.sim.state().t_s; })
      .def_property_readonly("steps", [](const Simulation& s) { return s.sim.state().steps; })
      .def_property_readonly(
          "on_ground", [](const Simulation& s) { return s.sim.state().touchdown.has_value(); })
      .def_property_readonly("fault",
                             [](const Simulation& s) -> py::object {
                               if (!s.sim.fault()) return py::none();
                               return py::str(s.sim.fault()->reason);
                             })
      .def_property_readonly(
          "schedule", [](const Simulation& s) { return ScheduleDict(s.sim.guidance().approach); })
      .def_property_readonly("scene", [](const Simulation& s) { return s.scene; });
}

}  // namespace vtol::python
