// The windsock by the runway: how it hangs in the logged wind, and where that puts the
// moving parts of the airfield model's windsock.
//
// The sim is 2-D, so the sock swings about its mast only to point along +x or -x, downwind.
// It is five bands (ICAO: orange, white, orange, white, orange), each a rigid piece hinged
// at the end of the one before, a chain that bends where a fabric sock sags. A sock fills
// about one band per 3 kt and flies straight out from 15 kt: the droop is linear in speed.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/asset_model.h"
#include "render/math.h"

namespace vtol::render {

inline constexpr int kWindsockBands = 5;
// The wind at which the sock flies straight out: 15 kt.
inline constexpr double kWindsockFullWind_mps = 7.72;

struct WindsockShape {
  float heading = 1.0f;  // +1: the sock points along +x (W_x > 0, a tailwind), -1: along -x
  // Each band's axis below the horizontal, mouth first: 0 flies straight out, pi/2 hangs
  // straight down.
  std::array<float, kWindsockBands> droop_rad{};
};

// How the sock hangs in the steady W_x at its height (the log's windsock_wx_mps). Limp,
// every band straight down, in calm air and when the wind is unknown (NaN: a log from
// before vtolsim logged it); straight out at kWindsockFullWind_mps and above; in between
// the bands toward the tail droop more than the mouth.
WindsockShape WindsockShapeIn(double wx_mps);

// The windsock's nodes in the airfield model, modelled flying straight out along +x:
// "windsock_swivel" (its origin on the mast's axis at the hinge height; it carries the
// hoop), "windsock_band_0".."4" (each origin on the sock's axis at the band's hinge, the
// first at the centre of the mouth) and "windsock_tail" (an empty node at the tail's end).
class WindsockRig {
 public:
  // The nodes that move, for GpuModel's animated nodes: the swivel, then the bands.
  static std::vector<std::string> MovingNodes();

  // Finds the nodes in `airfield`. Throws Error naming the model when one is missing or
  // they do not lie in a line along +x from the swivel.
  explicit WindsockRig(const ModelData& airfield);

  // The sock's axis as `shape` poses it, in the model's frame: the mouth's centre, each
  // band's hinge in turn, and the tail's end (kWindsockBands + 1 points).
  std::vector<Vec3f> Axis(const WindsockShape& shape) const;

  // For each of MovingNodes(): the transform GpuModel::Draw applies in that node's frame
  // to move it from where it is modelled to where `shape` puts it.
  std::vector<Mat4f> NodeTransforms(const WindsockShape& shape) const;

 private:
  // Each moving node's rigid motion, in the model's frame.
  std::vector<Mat4f> Motions(const WindsockShape& shape) const;

  Vec3f mast_top_m_ = Vec3f::Zero();                 // the swivel's origin
  std::array<float, kWindsockBands + 1> along_m_{};  // hinges and tail end: distance along +x
  std::vector<Mat4f> modelled_;                      // each moving node's transform in the model
};

}  // namespace vtol::render
