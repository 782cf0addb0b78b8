#include "plot/study_plots.h"

#include "plot/study_distribution_plots.h"
#include "plot/study_envelope_plots.h"
#include "plot/study_grid_plots.h"
#include "plot/write_figures.h"

namespace vtol::plot {

std::vector<Figure> StudyFigures(const StudyFiles& study) {
  std::vector<Figure> figures;
  const auto add = [&](std::optional<Figure> f) {
    if (f) figures.push_back(std::move(*f));
  };
  const bool touchdowns = HasTouchdowns(study);
  for (const StudyOutput& output : TerminalOutputs()) add(HistogramFigure(study, output));
  if (touchdowns) {
    for (const StudyOutput& output : TouchdownOutputs()) add(HistogramFigure(study, output));
  }
  add(TerminalScatterFigure(study));
  if (touchdowns) add(TouchdownPointsFigure(study));
  add(EnvelopeFigure(study, EnvelopeAbout::kNominal));
  add(EnvelopeFigure(study, EnvelopeAbout::kZero));
  add(GridFigure(study, TerminalOutputs(), "grid_terminal"));
  if (touchdowns) add(GridFigure(study, TouchdownOutputs(), "grid_touchdown"));
  return figures;
}

std::vector<std::filesystem::path> WriteStudyPlots(const std::filesystem::path& study_dir,
                                                   const std::filesystem::path& out_dir,
                                                   const PlotOptions& options) {
  return WriteFigures(out_dir, StudyFigures(ReadStudyFiles(study_dir)), options);
}

}  // namespace vtol::plot
