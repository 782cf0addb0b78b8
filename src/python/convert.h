// The package's values as Python sees them: numpy arrays of a struct field, dicts of a log
// row, of a schedule and of terminal errors, and JSON as Python objects.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "guidance/schedule.h"
#include "sim/run.h"
#include "sim/scene.h"

namespace vtol::python {

// One field of every element, as a read-only numpy array.
template <typename T>
pybind11::array_t<double> FieldColumn(const std::vector<T>& items, double T::*field) {
  pybind11::array_t<double> a(static_cast<pybind11::ssize_t>(items.size()));
  double* out = a.mutable_data();
  for (const T& item : items) *out++ = item.*field;
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

// A log row: a dict of every log.csv column, the phase a str.
pybind11::dict RowDict(const sim::LogRow& row);

// A whole log: a numpy array per column (read-only), the phase an object array of str.
pybind11::dict LogDict(const std::vector<sim::LogRow>& log);

// A guidance schedule, a numpy array per quantity of guidance::GuidancePoint.
pybind11::dict ScheduleDict(const guidance::GuidanceSchedule& schedule);

// dh_m, dvx_mps, dvz_mps.
pybind11::dict ErrorsDict(const sim::TerminalErrors& e);

pybind11::object JsonToPython(const nlohmann::json& j);

}  // namespace vtol::python
