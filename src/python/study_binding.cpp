// vtolsim.sweep's C++ half: a study flown and written to its directory as
// `vtolsim sweep SPEC --out DIR --no-plots` writes it (python/vtolsim/_study.py reads it back).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "base/output_set.h"
#include "python/bindings.h"
#include "study/run_study.h"

namespace vtol::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

// `vtolsim sweep SPEC --out DIR --no-plots`: the study's files in DIR (an output set, as the
// command's), with progress(done, total) called from the flying thread after each batch.
py::dict Sweep(const std::string& spec_path, const std::vector<std::string>& settings,
               const std::string& data_dir, const std::string& out_dir, int jobs, bool force,
               py::object progress) {
  const study::StudyInputs study =
      study::PrepareStudy(data_dir, study::LoadStudySpec(spec_path), settings);
  const study::StudyRecord record = study::DescribeStudy(study, data_dir, spec_path, settings);
  base::OutputSet out(out_dir, "sweep", base::Placement::kOwnDirectory, {force});
  study::StudyCounts counts;
  {
    py::gil_scoped_release release;
    counts = study::WriteStudy(study, record, spec_path, data_dir, out.staging(), jobs,
                               [&](std::uint64_t done, const study::StudyCounts& so_far) {
                                 py::gil_scoped_acquire gil;
                                 // Ctrl-C stops the study between batches (nothing is kept).
                                 if (PyErr_CheckSignals() != 0) throw py::error_already_set();
                                 if (!progress.is_none()) progress(done, so_far.cases);
                               });
  }
  out.Commit();
  py::dict d;
  d["cases"] = counts.cases;
  d["failed"] = counts.failed;
  d["by_status"] = counts.by_status;
  d["refusals"] = counts.refusals;
  return d;
}

}  // namespace

void BindStudy(py::module_& m) {
  m.def("sweep", &Sweep, py::arg("spec"), py::arg("settings"), py::arg("data_dir"), py::arg("out"),
        py::arg("jobs"), py::arg("force"), py::arg("progress"));
}

}  // namespace vtol::python
