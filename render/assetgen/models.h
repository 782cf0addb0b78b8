// The two generated models. Both use the renderer's world frame: X forward / downrange,
// Y up, Z to starboard; metres.
#pragma once

#include "render/assetgen/glb_writer.h"

namespace vtol::assetgen {

// A YHC-1A / CH-46-type tandem-rotor helicopter, origin at its centre of gravity. Nodes
// "rotor_fwd" and "rotor_aft" hold the rotors at their hubs; the renderer spins them about
// their local +Y axis.
Model MakeHelicopter();

// The airfield: terrain, runway (touchdown point at x = 0, threshold at x = -90 m) with its
// markings and lights, approach lights, taxiway, buildings and trees.
Model MakeAirfield();

}  // namespace vtol::assetgen
