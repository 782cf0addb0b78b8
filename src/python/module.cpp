// The extension module vtolsim._vtolsim: the flight core and the io and study layers, with
// vtolsim's errors as Python's (bad input is a ValueError naming the key, an output in the way
// a FileExistsError).
#include <pybind11/pybind11.h>

#include "base/data_dir.h"
#include "base/input_error.h"
#include "base/output_errors.h"
#include "base/version.h"
#include "python/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_vtolsim, m) {
  m.doc() = "vtolsim's C++ core; use the vtolsim package, which documents it";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const vtol::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const vtol::base::OutputRefused& e) {
      PyErr_SetString(PyExc_FileExistsError, e.what());
    } catch (const vtol::base::OutputFailed& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.attr("__version__") = vtol::base::Version();
  // The data this package was installed with, which provenance compares a run's tables to.
  m.def("set_shipped_data_dir", [](const std::string& dir) { vtol::base::SetShippedDataDir(dir); });
  vtol::python::BindScene(m);
  vtol::python::BindRun(m);
  vtol::python::BindSimulation(m);
  vtol::python::BindStudy(m);
  vtol::python::BindTools(m);
}
