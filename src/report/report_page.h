// The page `vtolsim report` writes: one self-contained HTML file, a pure function of what
// was read from the directory (report/report_inputs.h). docs/REPORT.md describes it.
//
// Safe whatever the files hold: every text from them is escaped (report/html_text.h); each
// SVG figure is an <img> of a data: URI, so its own markup can run no script and load
// nothing (and the figures' ids cannot clash, as inline <svg> elements' would); and the
// page carries a Content-Security-Policy that allows no script at all. It has none.
#pragma once

#include <string>

#include "report/report_inputs.h"

namespace vtol::report {

// The page's text (UTF-8). Sections, in order:
//   a run:   heading (scene, description, status), figures, video, summary (every leaf of
//            summary.json but its provenance), scene (scene.toml), provenance;
//   a study: heading (spec, cases), statistics (stats.json: status and outcome counts,
//            CEP, a row per column), figures, worst cases, spec and base scene, study record
//            (study.json).
std::string ReportPage(const ReportInputs& in);

}  // namespace vtol::report
