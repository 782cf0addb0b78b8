// Eq. (26): the mass decreases at the fuel flow of the trim point flown (Tables B-II..B-IV,
// looked up with the other trim values), held over a step.
#pragma once

namespace vtol::plant {

struct FuelBurn {
  double mass_kg = 0;
  double fuel_burned_kg = 0;  // since the start
};

inline FuelBurn BurnFuel(const FuelBurn& before, double fuel_flow_kgps, double dt_s) {
  const double burned_kg = fuel_flow_kgps * dt_s;
  return {before.mass_kg - burned_kg, before.fuel_burned_kg + burned_kg};
}

}  // namespace vtol::plant
