// vtolsim.Scene: a scene file (or keys alone) read and checked by the scene reader itself, so
// that Python meets the same keys, ranges and messages as the command line.
#include <pybind11/stl.h>

#include "base/checked_file.h"
#include "io/scene_file.h"
#include "io/scene_writer.h"
#include "io/vehicle_file.h"
#include "python/bindings.h"
#include "python/convert.h"

namespace vtol::python {

namespace py = pybind11;
namespace fs = std::filesystem;

std::shared_ptr<Scene> MakeScene(const std::string& text, const fs::path& origin,
                                 const std::vector<std::string>& settings,
                                 const fs::path& data_dir) {
  auto scene = std::make_shared<Scene>();
  scene->def = io::ParseScene(text, origin, settings);
  scene->model = std::make_shared<const sim::SimModel>(io::LoadSceneModel(data_dir, scene->def));
  scene->data_dir = data_dir;
  scene->provenance = io::MakeProvenance(*scene->model, data_dir, scene->def);
  scene->provenance.command = "python: vtolsim.run(" + origin.string() + ")";
  scene->text = text;
  scene->origin = origin;
  scene->settings = settings;
  return scene;
}

namespace {

// Keyword overrides as settings (python/vtolsim/_keys.py), and where the data is
// (_locate.py): taken from the package, so that vtolsim.Scene is this class itself, with the
// one constructor a user calls.
std::vector<std::string> SettingsOf(const py::kwargs& overrides) {
  return py::module_::import("vtolsim._keys")
      .attr("settings_of")(overrides)
      .cast<std::vector<std::string>>();
}

std::string DataDir() {
  return py::module_::import("vtolsim._locate").attr("data_dir")().cast<std::string>();
}

// Scene(path=None, **overrides): the file, or the defaults, with the overrides over it. The
// file is kept by its absolute path, so that replace() after a chdir finds it, and the
// vehicle file it names, again.
std::shared_ptr<Scene> NewScene(const py::object& path, const py::kwargs& overrides) {
  const std::vector<std::string> settings = SettingsOf(overrides);
  if (path.is_none()) return MakeScene("", "<keys>", settings, DataDir());
  const py::object os = py::module_::import("os");
  const std::string file = py::str(os.attr("fsdecode")(os.attr("fspath")(path)));
  const auto missing = [&](PyObject* type, const char* why) {
    PyErr_SetString(type, (why + file).c_str());
    throw py::error_already_set();
  };
  if (fs::is_directory(file)) missing(PyExc_IsADirectoryError, "a directory, not a scene file: ");
  if (!fs::exists(file)) missing(PyExc_FileNotFoundError, "no scene file ");
  return MakeScene(base::ReadWholeFile(file, "scene file"), fs::absolute(file), settings,
                   DataDir());
}

py::object ExpectOf(const Scene& s) {
  if (!s.def.expect) return py::none();
  return ErrorsDict(*s.def.expect);
}

}  // namespace

void BindScene(py::module_& m) {
  py::class_<Scene, std::shared_ptr<Scene>>(
      m, "Scene", R"doc(A scene: one run's definition, read and checked by the scene reader.

Scene(path=None, **overrides): the scene file at `path` (or the defaults) with keyword
overrides of its keys: sections as dicts (initial={"altitude_offset_m": 15}), dotted keys
(**{"sim.dt_s": 0.005}), vehicle={"fcs": {"k_vz": 1.2}}, gust=[{...}]. Raises
FileNotFoundError for a missing file, ValueError naming the file, line and key for what the
reader refuses (docs/SCENES.md lists the keys and ranges).)doc")
      .def_property_readonly(
          "name", [](const Scene& s) { return s.def.name; }, "The scene's name")
      .def_property_readonly(
          "description", [](const Scene& s) { return s.def.description; }, "Its description")
      .def_property_readonly(
          "report_run", [](const Scene& s) { return s.def.report_run; },
          "Its TR-64 Table 4 run number, 0 if none")
      .def_property_readonly("expect", &ExpectOf,
                             "Table 4's terminal errors (dh_m, dvx_mps, dvz_mps), or None")
      .def_property_readonly(
          "vehicle", [](const Scene& s) { return s.model->vehicle_name; }, "The vehicle's name")
      .def_property_readonly(
          "path", [](const Scene& s) { return s.origin.string(); }, "The scene file, or '<keys>'")
      .def_property_readonly(
          "settings", [](const Scene& s) { return s.settings; },
          "The overrides as KEY=VALUE settings (as --set)")
      .def_property_readonly(
          "data_dir", [](const Scene& s) { return s.data_dir.string(); },
          "Where its vehicle and tables were read")
      .def(
          "to_toml", [](const Scene& s) { return io::FormatResolvedScene(s.def, *s.model); },
          "The resolved scene as TOML: every key, defaults and vehicle numbers included")
      .def(
          "replace",
          [](const Scene& s, const py::kwargs& overrides) {
            std::vector<std::string> settings = s.settings;
            for (std::string& more : SettingsOf(overrides)) settings.push_back(std::move(more));
            return MakeScene(s.text, s.origin, settings, s.data_dir);
          },
          "A new scene: this one with more keyword overrides over it")
      .def(py::init(&NewScene), py::arg("path") = py::none())
      .def("__repr__", [](const Scene& s) {
        return "<vtolsim.Scene " + s.def.name + " (" + s.origin.string() + ")>";
      });
  m.def("scene_keys", [] {
    py::list keys;
    for (const io::SceneKey& k : io::SceneKeys()) {
      py::dict d;
      d["name"] = k.name;
      d["default"] = k.fallback ? py::cast(*k.fallback) : py::none();
      d["min"] = k.lo;
      d["max"] = k.hi;
      d["min_open"] = k.lo_open;
      d["max_open"] = k.hi_open;
      keys.append(d);
    }
    return keys;
  });
}

}  // namespace vtol::python
