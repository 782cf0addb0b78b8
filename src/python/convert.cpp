#include "python/convert.h"

#include <map>

#include "base/log_schema.h"

namespace vtol::python {

namespace py = pybind11;

py::dict RowDict(const sim::LogRow& row) {
  py::dict d;
#define VTOL_PY_FIELD(name) d[#name] = row.name;
  VTOL_LOG_NUMBER_COLUMNS(VTOL_PY_FIELD)
#undef VTOL_PY_FIELD
  d["phase"] = row.phase;
  return d;
}

py::dict LogDict(const std::vector<sim::LogRow>& log) {
  py::dict d;
#define VTOL_PY_COLUMN(name) d[#name] = FieldColumn(log, &sim::LogRow::name);
  VTOL_LOG_NUMBER_COLUMNS(VTOL_PY_COLUMN)
#undef VTOL_PY_COLUMN
  // The phases are literals: one Python str each, shared by the rows (an object array holds
  // references, where a fixed-width str array would copy every name into every row).
  std::map<const char*, py::str> names;
  py::object phases =
      py::module_::import("numpy").attr("empty")(log.size(), py::arg("dtype") = "O");
  for (std::size_t i = 0; i < log.size(); ++i) {
    auto [it, fresh] = names.try_emplace(log[i].phase);
    if (fresh) it->second = py::str(log[i].phase);
    phases[py::int_(i)] = it->second;
  }
  phases.attr("setflags")(py::arg("write") = false);
  d["phase"] = phases;
  return d;
}

py::dict ScheduleDict(const guidance::GuidanceSchedule& schedule) {
  using P = guidance::GuidancePoint;
  const auto& points = schedule.points();
  py::dict d;
  d["x_m"] = FieldColumn(points, &P::x_m);
  d["zn_m"] = FieldColumn(points, &P::zn_m);
  d["vxcn_mps"] = FieldColumn(points, &P::vxcn_mps);
  d["vzcn_mps"] = FieldColumn(points, &P::vzcn_mps);
  d["cvx_per_s"] = FieldColumn(points, &P::cvx_per_s);
  d["cvz_per_s"] = FieldColumn(points, &P::cvz_per_s);
  return d;
}

py::dict ErrorsDict(const sim::TerminalErrors& e) {
  py::dict d;
  d["dh_m"] = e.dh_m;
  d["dvx_mps"] = e.dvx_mps;
  d["dvz_mps"] = e.dvz_mps;
  return d;
}

py::object JsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace vtol::python
