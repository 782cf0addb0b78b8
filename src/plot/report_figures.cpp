#include "plot/report_figures.h"

#include <fmt/format.h>

#include <vector>

namespace vtol::plot {
namespace {

constexpr std::array<RunQuantity, 3> kInOrder = {RunQuantity::kAltitude, RunQuantity::kVx,
                                                 RunQuantity::kVz};
// Figure 11: 11a vertical velocity, 11b downrange velocity, 11c altitude.
constexpr std::array<RunQuantity, 3> kReversed = {RunQuantity::kVz, RunQuantity::kVx,
                                                  RunQuantity::kAltitude};

const std::vector<ReportFigure>& Figures() {
  // Table 4's "Run No." and "Figure No." columns; the conditions as Figures 9-23 caption them.
  static const std::vector<ReportFigure> figures = {
      {10, 9, "Nominal Initial Conditions", kInOrder},
      {11, 10, "δh_i = +50 m", kInOrder},
      {12, 11, "δh_i = -50 m", kReversed},
      {13, 12, "δV_{x_i} = -10 m/sec", kInOrder},
      {14, 13, "δV_{x_i} = +10 m/sec", kInOrder},
      {15, 14, "δV_{z_i} = -5 m/sec", kInOrder},
      {16, 15, "δV_{z_i} = +5 m/sec", kInOrder},
      {19, 16, "W_x = 10 m/sec", kInOrder},
      {20, 17, "W_x = -10 m/sec", kInOrder},
      {21, 18, "W_x = (5.0 + 0.02h) m/sec", kInOrder},
      {22, 19, "W_x = -(5.0 + 0.02h) m/sec", kInOrder},
      {23, 20, "W_z = 5 m/sec", kInOrder},
      {24, 21, "W_z = -5 m/sec", kInOrder},
      {25, 22, "M_i = +10%", kInOrder},
      {26, 23, "M_i = -10%", kInOrder}};
  return figures;
}

const char* QuantityName(RunQuantity q) {
  switch (q) {
    case RunQuantity::kAltitude:
      return "Altitude";
    case RunQuantity::kVx:
      return "Downrange Velocity";
    case RunQuantity::kVz:
      return "Vertical Velocity";
  }
  return "";
}

}  // namespace

std::optional<ReportFigure> ReportFigureOf(int run) {
  for (const ReportFigure& f : Figures()) {
    if (f.run == run) return f;
  }
  return std::nullopt;
}

std::string ReportFigureStem(const ReportFigure& f, int panel) {
  return fmt::format("fig{:02d}{}", f.figure, static_cast<char>('a' + panel));
}

std::string ReportFigureCaption(const ReportFigure& f, int panel) {
  // Figure 9's caption reads "with Nominal Initial Conditions", the others "with <error>".
  return fmt::format("Figure {}{}. {} vs Range with {}", f.figure, static_cast<char>('a' + panel),
                     QuantityName(f.panels[static_cast<std::size_t>(panel)]), f.condition);
}

}  // namespace vtol::plot
