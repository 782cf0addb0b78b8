// Where a flight is linearized: a trim point of the tables, flown by the simulation's own
// stages in still air. The FCS integrators take their trim values (eqs. 33-35), so that the
// FCS holds the trim controls, and the mass is the tables' (Table B-I).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "guidance/guidance_law.h"
#include "plant/kinematics.h"
#include "sim/model.h"
#include "sim/scene.h"
#include "sim/simulation.h"
#include "tables/trim_table.h"

namespace vtol::analysis {

// What is linearized: the constant model, a scene and the guidance that flies it.
struct Flight {
  const sim::SimModel& model;
  const sim::SceneDef& scene;
  const guidance::GuidanceModel& guidance;
};

// The scene as the linearization flies it: the rigid body in still air with perfect
// navigation (the linearization is of the deterministic model about a trim; winds, gusts,
// turbulence and sensor errors are inputs it does not take). `left_out` gets a line for
// each setting of `scene` that this drops.
sim::SceneDef StillAirScene(const sim::SceneDef& scene, std::vector<std::string>* left_out);

struct OperatingPoint {
  plant::Kinematics kin;              // the trim: theta = theta_o of the tables, q = 0
  sim::SimState state;                // the FCS integrators in trim, Table B-I's mass
  tables::TrimLookup trim;            // the tables at the point's velocity
  std::optional<double> nominal_x_m;  // set when the point is the nominal at this range
  // On a breakpoint of the tables' speeds or rates of descent, where the trim values'
  // slopes differ on either side: the Jacobians take their mean (docs/MODEL.md).
  bool on_speed_breakpoint = false;
  bool on_descent_breakpoint = false;
};

// Trim at velocity (V_x, V_z) (V_z positive descending), at range x_m and depth z_m.
OperatingPoint TrimAt(const sim::SimModel& model, double x_m, double z_m, double vx_mps,
                      double vz_mps);

// The approach's nominal at range x_m: its depth z_n and commanded velocity (V_xcn, V_zcn),
// where the guidance law (eqs. 16-17) commands that velocity itself.
OperatingPoint NominalAt(const sim::SimModel& model, const guidance::GuidanceModel& guidance,
                         double x_m);

// The guidance held constant: the point's velocity commanded everywhere, with no feedback.
guidance::GuidanceModel HeldCommands(const OperatingPoint& p);

}  // namespace vtol::analysis
