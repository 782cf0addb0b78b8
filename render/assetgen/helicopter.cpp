// The YHC-1A / CH-46-type tandem-rotor helicopter. Dimensions follow the Vertol 107 family
// (fuselage ~13.9 m, rotor diameter 15.2 m, hubs ~9.8 m apart, the aft rotor higher so the
// overlapping discs clear). Authored with the wheels on y = 0; the root node moves the
// origin to the centre of gravity, which is what the log's position refers to.
#include <cmath>
#include <string>

#include "render/assetgen/models.h"
#include "render/assetgen/profile.h"

namespace vtol::assetgen {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kRotorRadius_m = 7.6f;
const Vec3 kCg_m(-0.6f, 2.0f, 0.0f);  // ground frame: midway between the hubs
const Vec3 kHubFwd_m(4.3f, 3.95f, 0.0f);
const Vec3 kHubAft_m(-5.5f, 5.05f, 0.0f);

// Fuselage cross-section profiles, x from the tail (-7.1) to the nose tip (6.8).
const Profile kFuselageBottom({{6.80f, 1.20f},
                               {6.76f, 1.00f},
                               {6.68f, 0.86f},
                               {6.55f, 0.74f},
                               {6.35f, 0.66f},
                               {6.05f, 0.60f},
                               {5.65f, 0.57f},
                               {5.15f, 0.56f},
                               {-3.1f, 0.56f},
                               {-3.9f, 0.70f},
                               {-4.8f, 1.05f},
                               {-5.8f, 1.55f},
                               {-6.6f, 2.05f},
                               {-7.1f, 2.40f}});
const Profile kFuselageTop({{6.80f, 1.40f},
                            {6.76f, 1.62f},
                            {6.68f, 1.80f},
                            {6.55f, 1.98f},
                            {6.35f, 2.18f},
                            {6.05f, 2.40f},
                            {5.65f, 2.58f},
                            {5.15f, 2.72f},
                            {4.60f, 2.80f},
                            {-3.1f, 2.80f},
                            {-3.9f, 2.82f},
                            {-4.8f, 2.86f},
                            {-5.8f, 2.90f},
                            {-6.6f, 2.93f},
                            {-7.1f, 2.94f}});
const Profile kFuselageHalfWidth({{6.80f, 0.10f},
                                  {6.76f, 0.35f},
                                  {6.68f, 0.55f},
                                  {6.55f, 0.72f},
                                  {6.35f, 0.86f},
                                  {6.05f, 0.97f},
                                  {5.65f, 1.04f},
                                  {5.15f, 1.08f},
                                  {4.60f, 1.10f},
                                  {-3.1f, 1.10f},
                                  {-4.8f, 1.06f},
                                  {-5.8f, 0.98f},
                                  {-6.6f, 0.86f},
                                  {-7.1f, 0.72f}});

// Stations from x_start to x_end (x_start > x_end) every step_m, ends included.
std::vector<float> Stations(float x_start, float x_end, float step_m) {
  std::vector<float> xs;
  const int n = static_cast<int>(std::ceil((x_start - x_end) / step_m));
  for (int i = 0; i <= n; ++i) {
    xs.push_back(x_start - (x_start - x_end) * static_cast<float>(i) / static_cast<float>(n));
  }
  return xs;
}

bool IsCabinWindow(float x, float y, float z) {
  if (std::abs(z) < 0.95f || y < 1.62f || y > 2.08f) return false;
  for (const float center : {3.45f, 2.5f, 1.55f, 0.6f, -0.35f, -1.3f, -2.25f}) {
    if (std::abs(x - center) < 0.26f) return true;
  }
  return false;
}

std::string FuselageMaterial(float x, float y, float z) {
  const float top = kFuselageTop(x);
  const bool windscreen = x > 5.15f && x < 6.6f && y > 1.62f && y < top - 0.1f &&
                          std::abs(z) > 0.07f && std::abs(std::abs(z) - 0.78f) > 0.05f;
  const bool side_window = x > 4.45f && x <= 5.15f && y > 1.62f && y < 2.45f && std::abs(z) > 0.8f;
  const bool chin_window =
      x > 5.9f && y > 0.8f && y < 1.32f && std::abs(z) > 0.14f && std::abs(z) < 0.7f;
  if (windscreen || side_window || chin_window || IsCabinWindow(x, y, z)) return "glass";
  if ((x > 6.2f && y < 1.55f) || x < -6.05f) return "dayglo";
  if (y < 0.75f) return "paint_belly";
  return "paint";
}

void AddFuselage(MeshBuilder* b) {
  std::vector<Ring> rings;
  for (const float x : Stations(6.8f, -7.1f, 0.12f)) {
    rings.push_back(
        SuperellipseRing(x, kFuselageBottom(x), kFuselageTop(x), kFuselageHalfWidth(x), 3.2f, 40));
  }
  b->Loft(
      rings, [](int, int, const Vec3& c) { return FuselageMaterial(c.x(), c.y(), c.z()); }, true,
      true);
}

// A fairing lofted between x_start and x_end along the profiles given.
void AddFairing(MeshBuilder* b, float x_start, float x_end, const Profile& bottom,
                const Profile& top, const Profile& half_width, const Profile& z_center,
                float exponent, const std::function<std::string(const Vec3&)>& material) {
  std::vector<Ring> rings;
  for (const float x : Stations(x_start, x_end, 0.2f)) {
    rings.push_back(
        SuperellipseRing(x, bottom(x), top(x), half_width(x), exponent, 24, z_center(x)));
  }
  b->Loft(
      rings, [&](int, int, const Vec3& c) { return material(c); }, true, true);
}

void AddPylons(MeshBuilder* b) {
  const Profile flat_bottom({{0.0f, 2.55f}});
  const Profile centered({{0.0f, 0.0f}});
  AddFairing(b, 5.15f, 2.1f, flat_bottom,
             Profile({{5.15f, 2.78f},
                      {4.95f, 3.25f},
                      {4.6f, 3.52f},
                      {3.9f, 3.6f},
                      {3.1f, 3.45f},
                      {2.4f, 3.0f},
                      {2.1f, 2.82f}}),
             Profile({{5.15f, 0.35f},
                      {4.95f, 0.55f},
                      {4.6f, 0.64f},
                      {3.9f, 0.66f},
                      {3.1f, 0.6f},
                      {2.4f, 0.45f},
                      {2.1f, 0.25f}}),
             centered, 2.6f, [](const Vec3&) { return std::string("paint"); });
  // The tall aft pylon, its near-vertical rear face above the loading ramp.
  AddFairing(b, -1.6f, -7.15f, flat_bottom,
             Profile({{-1.6f, 2.85f},
                      {-2.2f, 3.25f},
                      {-3.2f, 3.85f},
                      {-4.4f, 4.45f},
                      {-5.4f, 4.72f},
                      {-6.4f, 4.7f},
                      {-7.0f, 4.55f},
                      {-7.15f, 4.4f}}),
             Profile({{-1.6f, 0.3f},
                      {-2.2f, 0.55f},
                      {-3.2f, 0.68f},
                      {-4.4f, 0.72f},
                      {-5.4f, 0.72f},
                      {-6.4f, 0.66f},
                      {-7.0f, 0.55f},
                      {-7.15f, 0.45f}}),
             centered, 2.6f,
             [](const Vec3& c) { return std::string(c.y() > 4.25f ? "dayglo" : "paint"); });
  // Rotor masts up to the hubs.
  b->Frustum("metal", Vec3(kHubFwd_m.x(), 3.4f, 0.0f), kHubFwd_m, 0.16f, 0.13f, 12, false);
  b->Frustum("metal", Vec3(kHubAft_m.x(), 4.6f, 0.0f), kHubAft_m, 0.16f, 0.13f, 12, false);
  // Anti-collision beacon on the aft pylon.
  b->Box("beacon", Vec3(-6.6f, 4.78f, 0.0f), Vec3(0.08f, 0.06f, 0.08f));
}

void AddEngines(MeshBuilder* b) {
  for (const float side : {-1.0f, 1.0f}) {
    const float z = side * 0.98f, y = 3.25f;
    b->Frustum("intake", Vec3(-2.25f, y, z), Vec3(-2.3f, y, z), 0.3f, 0.32f, 20, true);
    b->Frustum("paint", Vec3(-2.3f, y, z), Vec3(-2.65f, y, z), 0.32f, 0.42f, 20, false);
    b->Frustum("paint", Vec3(-2.65f, y, z), Vec3(-4.9f, y, z), 0.42f, 0.42f, 20, false);
    b->Frustum("exhaust", Vec3(-4.9f, y, z), Vec3(-5.3f, y, z), 0.42f, 0.3f, 20, true);
  }
}

void AddSponsonsAndGear(MeshBuilder* b) {
  for (const float side : {-1.0f, 1.0f}) {
    AddFairing(b, -0.2f, -4.45f,
               Profile({{-0.2f, 0.85f},
                        {-0.6f, 0.62f},
                        {-1.2f, 0.55f},
                        {-3.6f, 0.55f},
                        {-4.1f, 0.65f},
                        {-4.45f, 0.85f}}),
               Profile({{-0.2f, 1.15f},
                        {-0.6f, 1.38f},
                        {-1.2f, 1.42f},
                        {-3.6f, 1.42f},
                        {-4.1f, 1.32f},
                        {-4.45f, 1.1f}}),
               Profile({{-0.2f, 0.1f},
                        {-0.6f, 0.35f},
                        {-1.2f, 0.45f},
                        {-3.6f, 0.45f},
                        {-4.1f, 0.35f},
                        {-4.45f, 0.1f}}),
               Profile({{-0.2f, side * 1.1f},
                        {-0.6f, side * 1.25f},
                        {-1.2f, side * 1.35f},
                        {-3.6f, side * 1.35f},
                        {-4.1f, side * 1.25f},
                        {-4.45f, side * 1.1f}}),
               3.0f, [](const Vec3&) { return std::string("paint"); });
    // Main gear: oleo strut from the sponson to the axle, one wheel outboard.
    const float wheel_z = side * 1.62f;
    b->Frustum("metal", Vec3(-2.7f, 0.38f, side * 1.42f), Vec3(-2.7f, 0.8f, side * 1.42f), 0.07f,
               0.07f, 8, true);
    b->Frustum("metal", Vec3(-2.7f, 0.38f, side * 1.40f), Vec3(-2.7f, 0.38f, side * 1.52f), 0.05f,
               0.05f, 8, true);
    b->Frustum("tyre", Vec3(-2.7f, 0.38f, wheel_z - side * 0.12f),
               Vec3(-2.7f, 0.38f, wheel_z + side * 0.12f), 0.38f, 0.38f, 24, true);
  }
  // Nose gear: twin wheels on one strut.
  b->Frustum("metal", Vec3(4.55f, 0.28f, 0.0f), Vec3(4.55f, 0.62f, 0.0f), 0.07f, 0.07f, 8, true);
  b->Frustum("metal", Vec3(4.55f, 0.28f, -0.14f), Vec3(4.55f, 0.28f, 0.14f), 0.04f, 0.04f, 8, true);
  for (const float side : {-1.0f, 1.0f}) {
    b->Frustum("tyre", Vec3(4.55f, 0.28f, side * 0.12f), Vec3(4.55f, 0.28f, side * 0.29f), 0.28f,
               0.28f, 20, true);
  }
}

// The hull's upper surface at station x and lateral offset z (inverting the superellipse
// cross-section of AddFuselage), for framing the windows from inside.
float HullTopAt(float x, float z) {
  constexpr float kExponent = 3.2f;
  const float mid = 0.5f * (kFuselageTop(x) + kFuselageBottom(x));
  const float half = 0.5f * (kFuselageTop(x) - kFuselageBottom(x));
  const float u = std::min(std::abs(z) / kFuselageHalfWidth(x), 1.0f);
  return mid + half * std::pow(1.0f - std::pow(u, kExponent), 1.0f / kExponent);
}

// The cockpit seen from the pilot's seat: instrument panel and glareshield, windscreen
// pillars and sills. It sits inside the hull (hidden from outside); the cockpit camera
// draws it instead of the hull.
void AddCockpit(MeshBuilder* b) {
  constexpr float kInset_m = 0.04f;
  b->Box("cockpit_panel", Vec3(5.62f, 1.28f, 0.0f), Vec3(0.18f, 0.3f, 0.92f));
  b->Box("cockpit_panel", Vec3(5.52f, 1.595f, 0.0f), Vec3(0.12f, 0.015f, 0.95f));  // glareshield
  // Instruments on the panel's face, in front of each pilot.
  for (const float seat_z : {-0.45f, 0.45f}) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 2; ++j) {
        const Vec3 c(5.435f, 1.46f - 0.16f * static_cast<float>(j),
                     seat_z + 0.16f * (static_cast<float>(i) - 1.0f));
        b->Box("cockpit_bezel", c, Vec3(0.006f, 0.065f, 0.065f));
        b->Box("cockpit_dial", c - Vec3(0.007f, 0.0f, 0.0f), Vec3(0.002f, 0.05f, 0.05f));
      }
    }
  }
  // Windscreen pillars (centre and corners) up the nose's curve to the roof.
  for (const float z : {0.0f, -0.78f, 0.78f}) {
    Vec3 previous(6.64f, 1.6f, z);
    for (float x = 6.5f; x >= 5.1f; x -= 0.1f) {
      const Vec3 next(x, HullTopAt(x, z) - kInset_m, z * 0.97f);
      b->Beam("cockpit_frame", previous, next, 0.07f);
      previous = next;
    }
  }
  // The roof edge above the windscreen and the side-window sills.
  b->Beam("cockpit_frame", Vec3(5.12f, HullTopAt(5.12f, 0.0f) - kInset_m, -1.0f),
          Vec3(5.12f, HullTopAt(5.12f, 0.0f) - kInset_m, 1.0f), 0.09f);
  for (const float side : {-1.0f, 1.0f}) {
    b->Beam("cockpit_frame", Vec3(4.4f, 1.6f, side * 1.04f), Vec3(6.2f, 1.6f, side * 0.92f), 0.08f);
    b->Beam("cockpit_frame", Vec3(4.45f, 1.6f, side * 1.04f), Vec3(4.45f, 2.5f, side * 1.02f),
            0.08f);
  }
}

// Three blades, hub and cuffs, in the rotor's own frame (hub at the origin, shaft +Y).
// pitch_sign mirrors the blade pitch for the counter-rotating rotor.
MeshBuilder MakeRotor(float pitch_sign) {
  MeshBuilder b;
  b.Frustum("metal", Vec3(0.0f, -0.15f, 0.0f), Vec3(0.0f, 0.2f, 0.0f), 0.3f, 0.24f, 16, true);
  const float coning_rad = 2.5f * kPi / 180.0f;
  const float pitch_rad = pitch_sign * 8.0f * kPi / 180.0f;
  constexpr float kChord_m = 0.46f, kThickness_m = 0.06f, kRoot_m = 0.9f, kTip_m = 0.35f;
  for (int k = 0; k < 3; ++k) {
    const Mat3 r = RotY(2.0f * kPi * static_cast<float>(k) / 3.0f) * RotZ(coning_rad);
    const Mat3 blade = r * RotX(pitch_rad);
    const float span_m = kRotorRadius_m - kRoot_m - kTip_m;
    b.Box("blade", r * Vec3(kRoot_m + 0.5f * span_m, 0.0f, 0.0f),
          Vec3(0.5f * span_m, 0.5f * kThickness_m, 0.5f * kChord_m), blade);
    b.Box("blade_tip", r * Vec3(kRotorRadius_m - 0.5f * kTip_m, 0.0f, 0.0f),
          Vec3(0.5f * kTip_m, 0.5f * kThickness_m, 0.5f * kChord_m), blade);
    b.Box("metal", r * Vec3(0.6f, 0.0f, 0.0f), Vec3(0.35f, 0.08f, 0.14f), r);  // cuff
  }
  // A faint disc stands in for the motion blur a real camera would record.
  b.Disc("rotor_blur", Vec3(0.0f, 0.33f, 0.0f), kRotorRadius_m, 48, true);
  return b;
}

}  // namespace

Model MakeHelicopter() {
  Model model;
  model.materials = {
      {"paint", Vec3(0.2f, 0.215f, 0.21f), 1.0f, Vec3::Zero(), 0.5f},
      {"paint_belly", Vec3(0.13f, 0.14f, 0.14f), 1.0f, Vec3::Zero(), 0.6f},
      {"dayglo", Vec3(0.95f, 0.12f, 0.01f), 1.0f, Vec3::Zero(), 0.5f},
      {"glass", Vec3(0.015f, 0.02f, 0.03f), 1.0f, Vec3::Zero(), 0.05f},
      {"metal", Vec3(0.2f, 0.2f, 0.21f), 1.0f, Vec3::Zero(), 0.4f},
      {"tyre", Vec3(0.015f, 0.015f, 0.015f), 1.0f, Vec3::Zero(), 0.9f},
      {"intake", Vec3(0.01f, 0.01f, 0.01f), 1.0f, Vec3::Zero(), 0.9f},
      {"exhaust", Vec3(0.04f, 0.03f, 0.03f), 1.0f, Vec3::Zero(), 0.9f},
      {"blade", Vec3(0.025f, 0.025f, 0.025f), 1.0f, Vec3::Zero(), 0.6f},
      {"blade_tip", Vec3(0.85f, 0.6f, 0.03f), 1.0f, Vec3::Zero(), 0.6f},
      {"beacon", Vec3(0.3f, 0.0f, 0.0f), 1.0f, Vec3(1.0f, 0.05f, 0.02f), 0.5f},
      {"cockpit_panel", Vec3(0.02f, 0.02f, 0.022f), 1.0f, Vec3::Zero(), 0.8f},
      {"cockpit_frame", Vec3(0.03f, 0.032f, 0.035f), 1.0f, Vec3::Zero(), 0.7f},
      {"cockpit_bezel", Vec3(0.005f, 0.005f, 0.005f), 1.0f, Vec3::Zero(), 0.5f},
      {"cockpit_dial", Vec3(0.01f, 0.01f, 0.01f), 1.0f, Vec3(0.015f, 0.02f, 0.015f), 0.3f},
      {"rotor_blur", Vec3(0.03f, 0.03f, 0.03f), 0.16f, Vec3::Zero(), 0.9f},
  };
  MeshBuilder body;
  AddFuselage(&body);
  AddPylons(&body);
  AddEngines(&body);
  AddSponsonsAndGear(&body);
  AddCockpit(&body);
  model.meshes.push_back({"body", std::move(body)});
  model.meshes.push_back({"rotor_fwd_blades", MakeRotor(1.0f)});
  model.meshes.push_back({"rotor_aft_blades", MakeRotor(-1.0f)});

  model.root.name = "yhc1a";
  model.root.translation = -kCg_m;
  model.root.children.push_back(
      Node{"body", Vec3::Zero(), Eigen::Quaternionf::Identity(), Vec3::Ones(), 0, {}});
  model.root.children.push_back(
      Node{"rotor_fwd", kHubFwd_m, Eigen::Quaternionf::Identity(), Vec3::Ones(), 1, {}});
  model.root.children.push_back(
      Node{"rotor_aft", kHubAft_m, Eigen::Quaternionf::Identity(), Vec3::Ones(), 2, {}});
  return model;
}

}  // namespace vtol::assetgen
