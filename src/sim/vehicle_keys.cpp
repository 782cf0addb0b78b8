#include "sim/vehicle_keys.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "base/input_error.h"

namespace vtol::sim {
namespace {

using base::Closed;
using base::ClosedOpen;
using base::OpenClosed;
using M = SimModel;

}  // namespace

std::string VehicleNumber::Name() const {
  return std::string(group) + "." + std::string(key);
}

double VehicleNumber::Get(const SimModel& m) const {
  return *value(const_cast<SimModel&>(m));  // the accessors only point into it
}

const std::array<VehicleNumber, kVehicleNumberCount>& VehicleNumbers() {
  // The ranges hold any helicopter's; the signs of the gains are those eqs. (27)-(32) need
  // with the report's sign conventions (a positive stick is collective up, nose down).
  static const std::array<VehicleNumber, kVehicleNumberCount> keys = {{
      {"mass", "reference_kg", OpenClosed(0, 1e6),
       [](M& m) { return &m.vehicle.reference_mass_kg; }},
      {"mass", "operating_kg", OpenClosed(0, 1e6), [](M& m) { return &m.vehicle.mass_kg; }},
      {"mass", "pitch_inertia_kgm2", OpenClosed(0, 1e8), [](M& m) { return &m.vehicle.iyy_kgm2; }},
      {"controls", "collective_min_cm", Closed(-1000, 1000),
       [](M& m) { return &m.vehicle.dc_min_cm; }},
      {"controls", "collective_max_cm", Closed(-1000, 1000),
       [](M& m) { return &m.vehicle.dc_max_cm; }},
      {"controls", "longitudinal_min_cm", Closed(-1000, 1000),
       [](M& m) { return &m.vehicle.de_min_cm; }},
      {"controls", "longitudinal_max_cm", Closed(-1000, 1000),
       [](M& m) { return &m.vehicle.de_max_cm; }},
      {"fcs", "k_vx", ClosedOpen(-10, 0), [](M& m) { return &m.gains.k_vx_rad_s_per_m; }},
      {"fcs", "k_ivx", OpenClosed(0, 100), [](M& m) { return &m.gains.k_ivx_per_s; }},
      {"fcs", "t_q", Closed(0, 100), [](M& m) { return &m.gains.t_q_s; }},
      {"fcs", "k_theta", OpenClosed(0, 1e4), [](M& m) { return &m.gains.k_theta_cm_per_rad; }},
      {"fcs", "k_itheta", OpenClosed(0, 100), [](M& m) { return &m.gains.k_itheta_per_s; }},
      {"fcs", "k_vz", ClosedOpen(-1e4, 0), [](M& m) { return &m.gains.k_vz_cm_s_per_m; }},
      {"fcs", "k_z", OpenClosed(0, 100), [](M& m) { return &m.gains.k_z_per_s; }},
      {"commands", "vxc_min_mps", Closed(-40, 0),
       [](M& m) { return &m.command_limits.vxc_min_mps; }},
      {"commands", "vxc_max_mps", Closed(5, 80),
       [](M& m) { return &m.command_limits.vxc_max_mps; }},
      {"commands", "vzc_min_mps", Closed(-40, 0),
       [](M& m) { return &m.command_limits.vzc_min_mps; }},
      {"commands", "vzc_max_mps", Closed(0.5, 40),
       [](M& m) { return &m.command_limits.vzc_max_mps; }},
      {"gear", "fore_x_m", Closed(-50, 50), [](M& m) { return &m.gear.fore_x_m; }},
      {"gear", "aft_x_m", Closed(-50, 50), [](M& m) { return &m.gear.aft_x_m; }},
      {"gear", "z_m", OpenClosed(0, 20), [](M& m) { return &m.gear.z_m; }},
      {"gear", "wheel_radius_m", OpenClosed(0, 5), [](M& m) { return &m.gear.wheel_radius_m; }},
      {"gear", "stiffness_N_per_m", OpenClosed(0, 1e9),
       [](M& m) { return &m.gear.stiffness_N_per_m; }},
      {"gear", "damping_Ns_per_m", Closed(0, 1e8), [](M& m) { return &m.gear.damping_Ns_per_m; }},
      {"gear", "friction", Closed(0, 2), [](M& m) { return &m.gear.friction; }},
      {"touchdown", "limit_drop_height_m", OpenClosed(0, 10),
       [](M& m) { return &m.landing_limits.limit_drop_height_m; }},
      {"touchdown", "reserve_drop_factor", Closed(1, 10),
       [](M& m) { return &m.landing_limits.reserve_drop_factor; }},
      {"touchdown", "rotor_lift_ratio", ClosedOpen(0, 1),
       [](M& m) { return &m.landing_limits.rotor_lift_ratio; }},
      {"touchdown", "max_ground_speed_mps", OpenClosed(0, 100),
       [](M& m) { return &m.landing_limits.max_ground_speed_mps; }},
      {"touchdown", "min_pitch_deg", Closed(-90, 90),
       [](M& m) { return &m.landing_limits.min_pitch_deg; }},
      {"touchdown", "max_pitch_deg", Closed(-90, 90),
       [](M& m) { return &m.landing_limits.max_pitch_deg; }},
      {"touchdown", "crash_min_pitch_deg", Closed(-90, 90),
       [](M& m) { return &m.landing_limits.crash_min_pitch_deg; }},
      {"touchdown", "crash_max_pitch_deg", Closed(-90, 90),
       [](M& m) { return &m.landing_limits.crash_max_pitch_deg; }},
      {"fuel", "flow_factor", Closed(0, 10), [](M& m) { return &m.fuel_flow_factor; }},
  }};
  return keys;
}

bool VehicleSettings::Any() const {
  return std::any_of(set.begin(), set.end(), [](const auto& v) { return v.has_value(); });
}

namespace {

std::size_t IndexOf(std::string_view name) {
  const auto& keys = VehicleNumbers();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].Name() == name) return i;
  }
  throw InputError(fmt::format("'{}' is not a number of a vehicle file (docs/VEHICLES.md)", name));
}

}  // namespace

void VehicleSettings::Set(std::string_view name, double value) {
  set[IndexOf(name)] = value;
}

std::optional<double> VehicleSettings::Get(std::string_view name) const {
  return set[IndexOf(name)];
}

std::optional<VehicleProblem> FindVehicleProblem(const SimModel& m) {
  const tables::VehicleData& v = m.vehicle;
  if (!(v.dc_max_cm > v.dc_min_cm)) {
    return VehicleProblem{{"controls.collective_min_cm", "controls.collective_max_cm"},
                          "the collective's max travel must exceed its min"};
  }
  if (!(v.de_max_cm > v.de_min_cm)) {
    return VehicleProblem{{"controls.longitudinal_min_cm", "controls.longitudinal_max_cm"},
                          "the longitudinal stick's max travel must exceed its min"};
  }
  const tables::GearData& g = m.gear;
  if (!(g.fore_x_m > g.aft_x_m)) {
    return VehicleProblem{{"gear.fore_x_m", "gear.aft_x_m"},
                          "the fore gear must lie ahead of the aft gear"};
  }
  if (!(g.z_m > g.wheel_radius_m)) {
    return VehicleProblem{{"gear.z_m", "gear.wheel_radius_m"},
                          "the tyres' bottom (z_m below the c.g.) must lie below their axles: "
                          "z_m > wheel_radius_m"};
  }
  const tables::LandingLimits& l = m.landing_limits;
  if (!(l.crash_min_pitch_deg <= l.min_pitch_deg && l.min_pitch_deg < l.max_pitch_deg &&
        l.max_pitch_deg <= l.crash_max_pitch_deg)) {
    return VehicleProblem{{"touchdown.crash_min_pitch_deg", "touchdown.min_pitch_deg",
                           "touchdown.max_pitch_deg", "touchdown.crash_max_pitch_deg"},
                          "the attitudes must order crash_min_pitch_deg <= min_pitch_deg < "
                          "max_pitch_deg <= crash_max_pitch_deg"};
  }
  return std::nullopt;
}

SimModel WithVehicleSettings(const SimModel& m, const VehicleSettings& s) {
  SimModel out = m;
  if (!s.Any()) return out;
  const auto& keys = VehicleNumbers();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (s.set[i]) *keys[i].value(out) = *s.set[i];
  }
  if (const auto problem = FindVehicleProblem(out)) {
    std::vector<std::string> names;
    std::string where;
    for (const std::string& k : problem->keys) {
      names.push_back("vehicle." + k);
      const std::size_t i = IndexOf(k);
      if (where.empty() && s.set[i]) where = s.where[i];
    }
    throw InputError(fmt::format("{}{}'{}': {} (the scene's settings over vehicle {})", where,
                                 where.empty() ? "" : ": ", fmt::join(names, "', '"),
                                 problem->reason, m.vehicle_name));
  }
  FinishModel(out);
  return out;
}

}  // namespace vtol::sim
