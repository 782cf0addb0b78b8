// The generated models. Both use the renderer's world frame: X forward / downrange,
// Y up, Z to starboard; metres.
#pragma once

#include "render/assetgen/glb_writer.h"

namespace vtol::assetgen {

// A YHC-1A / CH-46-type tandem-rotor helicopter, origin at its centre of gravity. Nodes
// "rotor_fwd" and "rotor_aft" hold the rotors at their hubs; the renderer spins them about
// their local +Y axis.
Model MakeHelicopter();

// The airfield: terrain, runway (touchdown point at x = 0, threshold at x = -90 m) with its
// markings and lights, approach lights, taxiway, buildings, trees and a windsock.
Model MakeAirfield();

// Adds the windsock, its mast's foot at foot_m, to the airfield: its materials, its meshes
// and the nodes render/windsock.h moves ("windsock_swivel", "windsock_band_0".."4",
// "windsock_tail"), the sock modelled flying straight out along +x.
void AddWindsock(Model* airfield, const Vec3& foot_m);

}  // namespace vtol::assetgen
