// log.csv's columns, in the file's order: the one place they are named. The record a run
// logs (sim::LogRow), the writer (io/run_outputs), the plots' reader (plot/run_log) and the
// renderer's (render/flight_log) all take the names from here, so a column renamed or
// added here is renamed or added in all of them. Names carry units (docs/ARCHITECTURE.md);
// frames and signs are the report's (docs/OUTPUTS.md).
//
// A macro, because the names are both strings (the header, the readers' look-ups) and the
// fields of sim::LogRow, and only the preprocessor makes both from one list.
#pragma once

#include <array>
#include <string_view>

// X(name) for each numeric column, in file order. The text column `phase` follows them.
// clang-format off
#define VTOL_LOG_NUMBER_COLUMNS(X)                                                   \
  X(t_s)          /* time */                                                         \
  X(x_m)          /* downrange position; touchdown point at 0, negative before it */ \
  X(z_m)          /* vertical position, down positive */                             \
  X(h_m)          /* altitude, = -z_m */                                             \
  X(vx_mps)       /* downrange velocity */                                           \
  X(vz_mps)       /* vertical velocity, positive in descent */                       \
  X(theta_deg)    /* pitch attitude, nose-up positive */                             \
  X(q_dps)        /* pitch rate */                                                   \
  X(de_cm)        /* longitudinal stick */                                           \
  X(dc_cm)        /* collective stick */                                             \
  X(mass_kg)      /* mass, falling as fuel burns */                                  \
  X(vxc_mps)      /* the guidance's velocity commands */                             \
  X(vzc_mps)                                                                         \
  X(zn_m)         /* the nominal path at this range (z down, h up) */                \
  X(hn_m)                                                                            \
  X(vx_air_mps)   /* velocity relative to the air */                                 \
  X(vz_air_mps)                                                                      \
  X(xn_m)         /* the nominal's range (= x_m on the range-indexed law) */         \
  X(gear_load_N)  /* runway force on the gear (touchdown runs) */                    \
  X(wx_mps)       /* the wind at the aircraft, gusts and turbulence included */      \
  X(wz_mps)       /*   (W_z positive down) */                                        \
  X(gust_x_mps)   /* the part of it that is gusts and turbulence */                  \
  X(gust_z_mps)                                                                      \
  X(windsock_wx_mps) /* the steady W_x at 20 ft (6.1 m) at x = 0 */                  \
  X(x_nav_m)      /* what the navigation system measures of x, h, V_x, V_z */        \
  X(h_nav_m)                                                                         \
  X(vx_nav_mps)                                                                      \
  X(vz_nav_mps)                                                                      \
  X(vx_beyond_table_mps) /* how far vx_air_mps, vz_air_mps lie beyond the grid of */ \
  X(vz_beyond_table_mps) /*   Tables B-II..B-IV: < 0 below it, > 0 above, 0 in it */
// clang-format on

namespace vtol::base {

// Each column's name as a constant of the same name: log_column::theta_deg is "theta_deg",
// so a misspelt column is a compile error, not a missing column at run time.
namespace log_column {
#define VTOL_LOG_COLUMN_NAME(name) inline constexpr std::string_view name = #name;
VTOL_LOG_NUMBER_COLUMNS(VTOL_LOG_COLUMN_NAME)
#undef VTOL_LOG_COLUMN_NAME
// The nominal's phase being flown ("level", "glide", ...), or kOnGroundPhase from the first
// runway contact.
inline constexpr std::string_view phase = "phase";
}  // namespace log_column

// The phase column's value once the gear is on the runway, whatever the approach: the
// renderer stops showing the error to the nominal path there.
inline constexpr const char* kOnGroundPhase = "on-ground";

// Up to this far beyond the tables' grid a run is not said to leave it (no warning, no
// mark in the video): a hover holds V_x = 0, the speed table's first breakpoint, to cm/s
// either way, and 1 kt behind it Table B-II's trim attitude would differ by 0.06 degrees.
inline constexpr double kTableExcessTolerance_mps = 0.5;

// Every column, in file order.
inline constexpr std::array kLogColumns = {
#define VTOL_LOG_COLUMN_ENTRY(name) log_column::name,
    VTOL_LOG_NUMBER_COLUMNS(VTOL_LOG_COLUMN_ENTRY)
#undef VTOL_LOG_COLUMN_ENTRY
        log_column::phase};

}  // namespace vtol::base
