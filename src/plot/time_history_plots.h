// A run's time histories: what the range plots of Figures 9-23 cannot show. Against time
// t_s: altitude h with the nominal h_n, V_x and V_z with the guidance's commands V_xc, V_zc
// (eqs. 16-17), pitch attitude theta, pitch rate q and the two sticks delta_c, delta_e
// (eqs. 30-32), each limit drawn as a band: the region beyond it shaded, so a trace
// sitting on a stop (run 24's collective on 0 cm, Figure 21) lies on the band's edge. The
// landing's terminal phases, which collapse onto x = 0 against range, unfold here.
//
// File (as .png and .svg) in the run directory: history.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/figure.h"
#include "plot/run_limits.h"
#include "plot/run_log.h"

namespace vtol::plot {

// The colour of the region beyond a limit.
inline constexpr const char* kLimitBandColor = "#f3c9c4";

// The "history" figure of one run, titled `title` (gnuplot enhanced text). Reads the log's
// t_s, h_m, hn_m, vx_mps, vxc_mps, vz_mps, vzc_mps, theta_deg, q_dps, dc_cm, de_cm; throws
// InputError naming the log and the column when one is missing. A limit of `limits` that
// is empty is drawn without a band.
Figure TimeHistoryFigure(const RunLog& log, const std::string& title, const RunLimits& limits);

// Fits p.y.range to p's series (at least min_span tall, padded) and `limits` (both always
// when always_show_limits, as a stick's travel; otherwise each only when within one span of
// the series, as a command's bound), and puts a band beyond each limit in view before the
// series, across p.x.range. Nothing beyond the fit when `limits` is empty.
void FitWithLimitBands(Panel& p, const std::optional<Range>& limits, bool always_show_limits,
                       double min_span);

// The seconds the column `values` (sampled at times t_s) spends at or beyond `bound` on
// the side `below` (true: values <= bound), each row counted for the step to the next.
double SecondsAtLimit(const std::vector<double>& t_s, const std::vector<double>& values,
                      double bound, bool below);

}  // namespace vtol::plot
