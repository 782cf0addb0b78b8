// TR-64 Table A-I as printed: trim collective and angle of attack of the YHC-1A
// (13,400 lb, normal c.g., sea level), (1) by Boeing-Vertol, (2) by Appendix A's method.
#pragma once

#include <array>

namespace vtol::aero {

struct TableA1Row {
  double v_horizontal_kts;
  double climb_fpm;
  double dc_vertol_in;      // delta_c (1)
  double dc_report_in;      // delta_c (2)
  double alpha_vertol_deg;  // alpha (1)
  double alpha_report_deg;  // alpha (2)
};

inline constexpr std::array<TableA1Row, 7> kTableA1 = {{
    {40, 1500, 5.94, 6.12, -13.8, -14.5},
    {40, 0, 3.73, 3.47, 6.55, 6.35},
    {40, -1500, 1.25, 0.92, 27.2, 27.1},
    {80, 1500, 6.39, 7.36, -8.8, -10.5},
    {80, 0, 3.85, 4.24, 2.3, 1.6},
    {80, -1500, 1.16, 1.48, 13.7, 13.2},
    {100, 0, 4.68, 4.80, 1.4, 1.0},
}};

}  // namespace vtol::aero
