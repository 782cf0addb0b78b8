#include "sim/turbulence_field.h"

#include <algorithm>
#include <cmath>

#include "base/philox.h"

namespace vtol::sim {
namespace {

// The Philox key's second word for turbulence: a run's turbulence and its navigation errors
// (sim/navigation.h) draw different numbers from the same seed.
constexpr std::uint64_t kTurbulenceStream = 0x7475726275ULL;  // "turbu"

constexpr double kDeltaGrid = 0.01;  // in log(delta)

GustNormals Normals(const TurbulenceDef& def, std::int64_t step, GustAxis axis) {
  const std::array<double, 4> n = base::StandardNormals(
      {static_cast<std::uint64_t>(step), axis == GustAxis::kLongitudinal ? 0u : 1u, 0, 0},
      {static_cast<std::uint64_t>(def.seed), kTurbulenceStream});
  return {n[0], n[1], n[2]};
}

// The gusts of filter states at the intensities of `scales`.
Wind GustsOf(const GustFilters& filters, const TurbulenceState& t, const TurbulenceScales& scales) {
  return {scales.sigma_u_mps * filters.Output(GustAxis::kLongitudinal, t.u),
          scales.sigma_w_mps * filters.Output(GustAxis::kVertical, t.w)};
}

}  // namespace

TurbulenceScales ScalesAt(const TurbulenceDef& def, double altitude_m) {
  const double w20 = def.intensity ? Wind20Of(*def.intensity) : def.w20_mps.value_or(0);
  TurbulenceScales s = LowAltitudeScales(altitude_m, w20);
  s.sigma_u_mps = def.sigma_u_mps.value_or(s.sigma_u_mps);
  s.sigma_w_mps = def.sigma_w_mps.value_or(s.sigma_w_mps);
  s.scale_u_m = def.scale_u_m.value_or(s.scale_u_m);
  s.scale_w_m = def.scale_w_m.value_or(s.scale_w_m);
  return s;
}

GustFilters::GustFilters(TurbulenceForm form)
    : form_(form),
      reference_u_(DiscretizeGustFilter(form, GustAxis::kLongitudinal, 1, 1, 1, 1)),
      reference_w_(DiscretizeGustFilter(form, GustAxis::kVertical, 1, 1, 1, 1)) {}

const GustFilter& GustFilters::For(GustAxis axis, double delta) {
  const long point = std::lround(std::log(delta) / kDeltaGrid);
  auto& filters = axis == GustAxis::kLongitudinal ? u_ : w_;
  auto found = filters.find(point);
  if (found == filters.end()) {
    const double on_grid = std::exp(static_cast<double>(point) * kDeltaGrid);
    found = filters.emplace(point, DiscretizeGustFilter(form_, axis, 1, 1, 1, on_grid)).first;
  }
  return found->second;
}

const GustFilter& GustFilters::Reference(GustAxis axis) const {
  return axis == GustAxis::kLongitudinal ? reference_u_ : reference_w_;
}

double GustFilters::Output(GustAxis axis, const GustState& x) const {
  return GustOf(Reference(axis), x);
}

TurbulenceState StartTurbulence(const TurbulenceDef& def, const GustFilters& filters,
                                double altitude_m) {
  TurbulenceState t{
      StationaryGust(filters.Reference(GustAxis::kLongitudinal),
                     Normals(def, 0, GustAxis::kLongitudinal)),
      StationaryGust(filters.Reference(GustAxis::kVertical), Normals(def, 0, GustAxis::kVertical)),
      {}};
  t.gust = GustsOf(filters, t, ScalesAt(def, altitude_m));
  return t;
}

TurbulenceState AdvanceTurbulence(const TurbulenceDef& def, GustFilters& filters,
                                  const TurbulenceState& state, std::int64_t step,
                                  double altitude_m, double speed_mps, double dt_s) {
  const TurbulenceScales scales = ScalesAt(def, altitude_m);
  const double flown_m = std::max(speed_mps, def.min_speed_mps) * dt_s;
  TurbulenceState t{AdvanceGust(filters.For(GustAxis::kLongitudinal, flown_m / scales.scale_u_m),
                                state.u, Normals(def, step, GustAxis::kLongitudinal)),
                    AdvanceGust(filters.For(GustAxis::kVertical, flown_m / scales.scale_w_m),
                                state.w, Normals(def, step, GustAxis::kVertical)),
                    {}};
  t.gust = GustsOf(filters, t, scales);
  return t;
}

}  // namespace vtol::sim
