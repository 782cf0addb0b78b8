// The windsock beside the runway: a mast, a swivel with its hoop, and a sock of five bands
// (ICAO Annex 14: orange and white, the first and last bands the darker colour), each band
// a node of its own so that the renderer can hang the sock in the logged wind
// (render/windsock.h). Modelled flying straight out along +x. Sizes are the FAA L-807's:
// a 12 ft (3.66 m) sock with a 36 in (0.91 m) mouth; the sock's axis at 20 ft (6.1 m),
// the height at which vtolsim takes the windsock's wind (sim/wind.h).
#include <cmath>
#include <string>

#include "render/assetgen/models.h"

namespace vtol::assetgen {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr int kBands = 5;
constexpr float kHinge_m = 6.096f;      // the sock's axis above the ground
constexpr float kSockLength_m = 3.66f;  // mouth to tail
constexpr float kMouthRadius_m = 0.457f;
constexpr float kTailRadius_m = 0.2f;
constexpr float kMouthOffset_m = 0.6f;  // the mouth's centre from the mast's axis
constexpr float kOverlap_m = 0.06f;     // how far each band runs on under the next (MakeBand)
constexpr float kOverlapNarrowing_m = 0.03f;
constexpr float kFabric_m = 0.01f;  // between the outer and the inner wall
constexpr int kSides = 16;

float SockRadius(float along_m) {
  return kMouthRadius_m + (kTailRadius_m - kMouthRadius_m) * along_m / kSockLength_m;
}

// A band of fabric along +x from the origin: an open frustum with an inner wall facing
// inwards, so that a view into the mouth or the tail sees the inside and not the sky.
// With `overlap`, it runs on under the next band, narrowing, so that a bend in the sock
// shows no gap on its outside and does not poke through on its inside.
MeshBuilder MakeBand(const std::string& material, float start_m, float length_m, bool overlap) {
  MeshBuilder b;
  const float r0 = SockRadius(start_m), r1 = SockRadius(start_m + length_m);
  const Vec3 p0 = Vec3::Zero(), p1(length_m, 0.0f, 0.0f);
  b.Frustum(material, p0, p1, r0, r1, kSides, false);
  if (overlap) {
    b.Frustum(material, p1, p1 + Vec3(kOverlap_m, 0.0f, 0.0f), r1, r1 - kOverlapNarrowing_m, kSides,
              false);
  }
  const float slope = (r0 - r1) / length_m;
  for (int i = 0; i < kSides; ++i) {
    const float a0 = 2.0f * kPi * static_cast<float>(i) / kSides;
    const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / kSides;
    const Vec3 d0(0.0f, std::cos(a0), std::sin(a0)), d1(0.0f, std::cos(a1), std::sin(a1));
    const Vec3 n0 = -(d0 + slope * Vec3::UnitX()).normalized();
    const Vec3 n1 = -(d1 + slope * Vec3::UnitX()).normalized();
    const float q0 = r0 - kFabric_m, q1 = r1 - kFabric_m;
    const Vec3 a = p0 + q0 * d0, c = p1 + q1 * d1;
    const Vec3 inward = -(d0 + d1);
    b.OrientedTriangle(material, a, p0 + q0 * d1, c, n0, n1, n1, inward);
    b.OrientedTriangle(material, a, c, p1 + q1 * d0, n0, n1, n0, inward);
  }
  return b;
}

// The swivel, at the top of the mast: a sleeve about the mast, an arm out along +x, and
// the hoop that holds the sock's mouth open.
MeshBuilder MakeSwivel() {
  MeshBuilder b;
  b.Frustum("windsock_mast", Vec3(0.0f, -0.2f, 0.0f), Vec3(0.0f, 0.2f, 0.0f), 0.09f, 0.09f, 8,
            true);
  b.Beam("structure", Vec3::Zero(), Vec3(kMouthOffset_m - kMouthRadius_m, 0.0f, 0.0f), 0.05f);
  for (int i = 0; i < kSides; ++i) {
    const float a0 = 2.0f * kPi * static_cast<float>(i) / kSides;
    const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / kSides;
    const auto on_hoop = [](float a) {
      return Vec3(kMouthOffset_m, kMouthRadius_m * std::sin(a), kMouthRadius_m * std::cos(a));
    };
    b.Beam("structure", on_hoop(a0), on_hoop(a1), 0.035f);
  }
  return b;
}

MeshBuilder MakeMast() {
  MeshBuilder b;
  b.Box("concrete", Vec3(0.0f, 0.1f, 0.0f), Vec3(0.4f, 0.1f, 0.4f));
  b.Frustum("windsock_mast", Vec3::Zero(), Vec3(0.0f, kHinge_m + 0.35f, 0.0f), 0.08f, 0.05f, 8,
            true);
  return b;
}

}  // namespace

void AddWindsock(Model* model, const Vec3& foot_m) {
  const Vec3 none = Vec3::Zero();
  model->materials.push_back({"windsock_orange", Vec3(0.8f, 0.1f, 0.01f), 1.0f, none, 0.9f});
  model->materials.push_back({"windsock_white", Vec3(0.7f, 0.7f, 0.68f), 1.0f, none, 0.9f});
  model->materials.push_back({"windsock_mast", Vec3(0.55f, 0.55f, 0.53f), 1.0f, none, 0.6f});

  const auto add_mesh = [&](const std::string& name, MeshBuilder builder) {
    model->meshes.push_back({name, std::move(builder)});
    return static_cast<int>(model->meshes.size()) - 1;
  };
  const auto node = [](const std::string& name, const Vec3& at, int mesh) {
    return Node{name, at, Eigen::Quaternionf::Identity(), Vec3::Ones(), mesh, {}};
  };
  Node windsock = node("windsock", foot_m, add_mesh("windsock_mast", MakeMast()));
  windsock.children.push_back(node("windsock_swivel", Vec3(0.0f, kHinge_m, 0.0f),
                                   add_mesh("windsock_swivel", MakeSwivel())));
  const float band_m = kSockLength_m / kBands;
  for (int i = 0; i < kBands; ++i) {
    const std::string name = "windsock_band_" + std::to_string(i);
    const float start_m = band_m * static_cast<float>(i);
    const std::string material = i % 2 == 0 ? "windsock_orange" : "windsock_white";
    windsock.children.push_back(
        node(name, Vec3(kMouthOffset_m + start_m, kHinge_m, 0.0f),
             add_mesh(name, MakeBand(material, start_m, band_m, i + 1 < kBands))));
  }
  windsock.children.push_back(
      node("windsock_tail", Vec3(kMouthOffset_m + kSockLength_m, kHinge_m, 0.0f), -1));
  model->root.children.push_back(windsock);
}

}  // namespace vtol::assetgen
