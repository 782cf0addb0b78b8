// TR-64's numbering of its run figures: Table 4 gives each run's figure (run 10 -> Figure 9
// ... run 26 -> Figure 23), each figure three panels, a altitude, b downrange velocity,
// c vertical velocity vs range, except Figure 11 (run 12), printed in the order c, b, a:
// 11a vertical velocity, 11b downrange velocity, 11c altitude. The captions are the
// report's, its OCR slips mended ("\epsilon h_i" in 10c, "M_1" in 23b, "r/sec" in 19b).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace vtol::plot {

// Which quantity a panel shows, in the run plots' order.
enum class RunQuantity { kAltitude, kVx, kVz };

struct ReportFigure {
  int run = 0;                        // TR-64 run number (Table 4)
  int figure = 0;                     // its figure, 9..23
  std::string condition;              // "δh_i = +50 m", gnuplot enhanced text
  std::array<RunQuantity, 3> panels;  // what panels a, b, c show
};

// The figure of a Table 4 run; nothing for a run the report has no figure of.
std::optional<ReportFigure> ReportFigureOf(int run);

// "fig09a": the file stem of panel 0..2 (a..c).
std::string ReportFigureStem(const ReportFigure& f, int panel);

// "Figure 11a. Vertical Velocity vs Range with δh_i = -50 m", as the report captions it.
std::string ReportFigureCaption(const ReportFigure& f, int panel);

}  // namespace vtol::plot
