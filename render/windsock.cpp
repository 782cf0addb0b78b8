#include "render/windsock.h"

#include <algorithm>
#include <cmath>

#include "render/error.h"

namespace vtol::render {
namespace {

// The chain of the sock's axis, relative to the mast top in the swivel's frame (flying
// along +x): the mouth, each band's hinge, the tail's end.
std::array<Vec3f, kWindsockBands + 1> Chain(const std::array<float, kWindsockBands + 1>& along_m,
                                            const WindsockShape& shape) {
  std::array<Vec3f, kWindsockBands + 1> points;
  points[0] = Vec3f(along_m[0], 0.0f, 0.0f);
  for (int i = 0; i < kWindsockBands; ++i) {
    const auto b = static_cast<size_t>(i);
    const float length_m = along_m[b + 1] - along_m[b];
    const float droop = shape.droop_rad[b];
    points[b + 1] = points[b] + length_m * Vec3f(std::cos(droop), -std::sin(droop), 0.0f);
  }
  return points;
}

// The swivel's turn about the mast (+Y): none to point along +x, a half turn for -x.
Mat4f Yaw(const WindsockShape& shape) {
  return Rotation(Vec3f::UnitY(), shape.heading < 0.0f ? kPi : 0.0f);
}

}  // namespace

WindsockShape WindsockShapeIn(double wx_mps) {
  WindsockShape shape;
  const bool known = std::isfinite(wx_mps);
  shape.heading = known && wx_mps < 0.0 ? -1.0f : 1.0f;
  const double speed_mps = known ? std::abs(wx_mps) : 0.0;
  const double slack = 1.0 - std::min(speed_mps / kWindsockFullWind_mps, 1.0);  // 1: limp
  for (int i = 0; i < kWindsockBands; ++i) {
    // The air slows through the sock, so the tail sags up to half as much again as the
    // mouth; straight down is as far as any band can hang.
    const double sag = 1.0 + 0.5 * i / (kWindsockBands - 1);
    shape.droop_rad[static_cast<size_t>(i)] =
        static_cast<float>(0.5 * static_cast<double>(kPi) * std::min(1.0, slack * sag));
  }
  return shape;
}

std::vector<std::string> WindsockRig::MovingNodes() {
  std::vector<std::string> names = {"windsock_swivel"};
  for (int i = 0; i < kWindsockBands; ++i) names.push_back("windsock_band_" + std::to_string(i));
  return names;
}

WindsockRig::WindsockRig(const ModelData& airfield) {
  // Each node's transform in the model (parents come before their children).
  std::vector<Mat4f> global(airfield.nodes.size(), Mat4f::Identity());
  for (size_t i = 0; i < airfield.nodes.size(); ++i) {
    const NodeData& node = airfield.nodes[i];
    global[i] =
        node.parent < 0 ? node.local : global[static_cast<size_t>(node.parent)] * node.local;
  }
  const auto modelled = [&](const std::string& name) -> const Mat4f& {
    const int i = airfield.FindNode(name);
    if (i < 0) throw Error("asset '" + airfield.source + "' has no node named '" + name + "'");
    return global[static_cast<size_t>(i)];
  };
  for (const std::string& name : MovingNodes()) modelled_.push_back(modelled(name));
  mast_top_m_ = modelled_[0].block<3, 1>(0, 3);
  for (size_t i = 0; i < along_m_.size(); ++i) {
    const Mat4f& node = i < kWindsockBands ? modelled_[i + 1] : modelled("windsock_tail");
    const Vec3f offset = node.block<3, 1>(0, 3) - mast_top_m_;
    along_m_[i] = offset.x();
    const float before_m = i == 0 ? 0.0f : along_m_[i - 1];
    if (std::abs(offset.y()) > 1e-3f || std::abs(offset.z()) > 1e-3f || !(offset.x() > before_m)) {
      throw Error("asset '" + airfield.source +
                  "': the windsock's hinges do not run along +x from its swivel");
    }
  }
}

std::vector<Vec3f> WindsockRig::Axis(const WindsockShape& shape) const {
  const Mat3f yaw = Yaw(shape).block<3, 3>(0, 0);
  std::vector<Vec3f> axis;
  for (const Vec3f& point : Chain(along_m_, shape)) axis.push_back(mast_top_m_ + yaw * point);
  return axis;
}

std::vector<Mat4f> WindsockRig::Motions(const WindsockShape& shape) const {
  // Each piece turns with the swivel about the mast; a band also turns down about its
  // hinge (-Z takes +x towards -y) and moves to where the band before it ends.
  const Mat4f about_mast = Translation(mast_top_m_) * Yaw(shape);
  const Mat4f from_mast = Translation(-mast_top_m_);
  const std::array<Vec3f, kWindsockBands + 1> chain = Chain(along_m_, shape);
  std::vector<Mat4f> motions = {about_mast * from_mast};
  for (size_t i = 0; i < kWindsockBands; ++i) {
    motions.push_back(about_mast * Translation(chain[i]) *
                      Rotation(Vec3f::UnitZ(), -shape.droop_rad[i]) *
                      Translation(Vec3f(-along_m_[i], 0.0f, 0.0f)) * from_mast);
  }
  return motions;
}

std::vector<Mat4f> WindsockRig::NodeTransforms(const WindsockShape& shape) const {
  // GpuModel draws a moving node at modelled * transform: the motion seen from the node.
  std::vector<Mat4f> transforms = Motions(shape);
  for (size_t i = 0; i < transforms.size(); ++i) {
    transforms[i] = modelled_[i].inverse() * transforms[i] * modelled_[i];
  }
  return transforms;
}

}  // namespace vtol::render
