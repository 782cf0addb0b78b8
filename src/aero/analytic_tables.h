// The trim of Tables B-II..B-IV in the terms of Table A-I: collective in inches and the
// fuselage angle of attack alpha = theta_o - gamma, at a horizontal speed (kts) and climb
// rate (ft/min). Boeing-Vertol computed both, so this is Table A-I's column (1) at any
// condition of the grid.
#pragma once

#include "tables/trim_table.h"

namespace vtol::aero {

struct TableTrimInReportUnits {
  double dc_in = 0;      // trim collective stick
  double de_in = 0;      // trim longitudinal stick
  double theta_deg = 0;  // trim pitch attitude theta_o
  double gamma_deg = 0;  // flight path angle, climbing positive
  double alpha_deg = 0;  // theta_o - gamma
  bool outside = false;  // clamped at the edge of the tables' grid
};

// The tables are SI with the rate of descent positive down: climb = -V_z.
TableTrimInReportUnits LookupTableTrim(const tables::TrimTable& table, double v_horizontal_kts,
                                       double climb_fpm);

}  // namespace vtol::aero
