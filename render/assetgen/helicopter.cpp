// The YHC-1A / CH-46-type tandem-rotor helicopter. Dimensions follow the Vertol 107 family
// (fuselage ~13.9 m, rotor diameter 15.2 m, hubs ~9.8 m apart, the aft rotor higher so the
// overlapping discs clear). Authored with the wheels on y = 0; the root node moves the
// origin to the centre of gravity, which is what the log's position refers to.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

// The hull's half width at station x and height y (the superellipse of AddFuselage again).
float HullHalfWidthAt(float x, float y) {
  constexpr float kExponent = 3.2f;
  const float mid = 0.5f * (kFuselageTop(x) + kFuselageBottom(x));
  const float half = 0.5f * (kFuselageTop(x) - kFuselageBottom(x));
  const float v = std::min(std::abs(y - mid) / half, 1.0f);
  return kFuselageHalfWidth(x) * std::pow(1.0f - std::pow(v, kExponent), 1.0f / kExponent);
}

// The pilot's eye, right seat (render/camera.cpp's kPilotEye_body_m plus kCg_m). The
// cockpit is laid out around what it sees: the view spans about 15 deg above to 40 deg
// below the body axis, 44 deg either side.
const Vec3 kPilotEye_m(4.95f, 1.95f, 0.45f);

Vec3 OnCircle(const Vec3& c, const Vec3& e1, const Vec3& e2, float r, float angle_rad) {
  return c + r * (std::cos(angle_rad) * e1 + std::sin(angle_rad) * e2);
}

// A flat disc of radius r about c in the plane of the unit axes e1, e2, facing e1 x e2.
void FlatDisc(MeshBuilder* b, const std::string& material, const Vec3& c, const Vec3& e1,
              const Vec3& e2, float r, int segments) {
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(segments);
    b->FlatTriangle(material, c, OnCircle(c, e1, e2, r, a0), OnCircle(c, e1, e2, r, a1),
                    c - e1.cross(e2));
  }
}

// A bevelled ring from a circle about c_in (radius r_in) out to one about c_out, c_in
// standing `height` in front of c_out along e1 x e2: smooth, so the light runs round it.
void Bevel(MeshBuilder* b, const std::string& material, const Vec3& c_out, const Vec3& e1,
           const Vec3& e2, float r_in, float r_out, float height, int segments) {
  const Vec3 n = e1.cross(e2);
  const Vec3 c_in = c_out + height * n;
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(segments);
    const Vec3 u0 = OnCircle(Vec3::Zero(), e1, e2, 1.0f, a0);
    const Vec3 u1 = OnCircle(Vec3::Zero(), e1, e2, 1.0f, a1);
    const Vec3 n0 = ((r_out - r_in) * n + height * u0).normalized();
    const Vec3 n1 = ((r_out - r_in) * n + height * u1).normalized();
    const Vec3 p0 = c_in + r_in * u0, p1 = c_in + r_in * u1;
    const Vec3 q0 = c_out + r_out * u0, q1 = c_out + r_out * u1;
    b->OrientedTriangle(material, p0, q0, q1, n0, n0, n1, n0 + n1);
    b->OrientedTriangle(material, p0, q1, p1, n0, n1, n1, n0 + n1);
  }
}

// A thin flat bar from `from` to `to` in the plane whose normal is n, half_width across.
void FlatBar(MeshBuilder* b, const std::string& material, const Vec3& from, const Vec3& to,
             const Vec3& n, float half_width) {
  const Vec3 across = n.cross(to - from).normalized() * half_width;
  b->FlatQuad(material, from - across, to - across, to + across, from + across, from - n);
}

// The instrument panel's face: a plane through `top` (its upper edge, at z = 0), tilted
// back so that it faces the pilot's eye above it.
struct PanelFace {
  Vec3 top;
  Vec3 up;      // along the face, upwards (and forwards)
  Vec3 normal;  // towards the pilot
  Vec3 At(float s, float z) const { return top - s * up + z * Vec3::UnitZ(); }
  // A rectangle on (or parallel to) the face, centred on c.
  void Rect(MeshBuilder* b, const std::string& material, const Vec3& c, float half_z,
            float half_up) const {
    const Vec3 dz = half_z * Vec3::UnitZ(), du = half_up * up;
    b->FlatQuad(material, c - dz - du, c + dz - du, c + dz + du, c - dz + du, c - normal);
  }
};

enum class Dial {
  kClock,     // twelve ticks round the face: altimeter, vertical speed, clock
  kGauge,     // a 270 deg scale with a green band: airspeed, engine and rotor gauges
  kHeading,   // twelve ticks, a lubber mark at the top and a course arrow across
  kAttitude,  // sky over ground, a horizon bar, the aircraft symbol and a bank scale
};

// A round instrument on the panel face at c: a bevelled light bezel, a dark face lit a
// little from within, its markings and a needle at `reading` (0-1 of the scale).
void AddInstrument(MeshBuilder* b, const PanelFace& face, const Vec3& c, float r, Dial dial,
                   float reading) {
  const Vec3& n = face.normal;
  const Vec3 e1 = Vec3::UnitZ(), e2 = face.up;  // e1 x e2 = n; angle 0 = right, 90 = up
  const int segments = r > 0.04f ? 16 : 12;
  constexpr float kBezelDepth_m = 0.012f, kFaceDepth_m = 0.009f, kDegToRad = kPi / 180.0f;
  Bevel(b, "cockpit_bezel", c, e1, e2, 0.84f * r, 1.1f * r, kBezelDepth_m, segments);
  const Vec3 face_c = c + kFaceDepth_m * n;  // recessed behind the bezel
  // Markings sit just above the face, needles above them.
  const Vec3 band = face_c + 0.0003f * n, mark = face_c + 0.0006f * n, top = face_c + 0.0012f * n;
  // A graduation from r0 to r1 (fractions of r) at angle_deg: a wedge pointing inwards,
  // one triangle rather than a bar's two (llvmpipe pays for each small triangle).
  const auto tick = [&](const std::string& material, float angle_deg, float r0, float r1,
                        float half_width) {
    const float a = angle_deg * kDegToRad;
    const Vec3 across = OnCircle(Vec3::Zero(), e1, e2, half_width, a + 0.5f * kPi);
    const Vec3 tip = OnCircle(mark, e1, e2, r0 * r, a), end = OnCircle(mark, e1, e2, r1 * r, a);
    b->FlatTriangle(material, tip, end - across, end + across, mark - n);
  };
  const auto needle = [&](const std::string& material, float angle_deg, float r0, float r1,
                          float half_width) {
    FlatBar(b, material, OnCircle(top, e1, e2, r0 * r, angle_deg * kDegToRad),
            OnCircle(top, e1, e2, r1 * r, angle_deg * kDegToRad), n, half_width);
  };
  if (dial == Dial::kAttitude) {
    for (int i = 0; i < segments; ++i) {
      const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
      const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(segments);
      b->FlatTriangle(i < segments / 2 ? "cockpit_adi_sky" : "cockpit_adi_ground", face_c,
                      OnCircle(face_c, e1, e2, 0.9f * r, a0),
                      OnCircle(face_c, e1, e2, 0.9f * r, a1), face_c - n);
    }
    FlatBar(b, "cockpit_marking", mark - 0.8f * r * e1, mark + 0.8f * r * e1, n, 0.0012f);
    const Vec3 symbol = top - 0.04f * r * e2;  // the little aircraft's wings
    FlatBar(b, "cockpit_symbol", symbol - 0.5f * r * e1, symbol - 0.15f * r * e1, n, 0.0022f);
    FlatBar(b, "cockpit_symbol", symbol + 0.15f * r * e1, symbol + 0.5f * r * e1, n, 0.0022f);
    for (const float a : {60.0f, 75.0f, 90.0f, 105.0f, 120.0f}) {
      tick("cockpit_marking", a, 0.72f, 0.86f, 0.0017f);
    }
    return;
  }
  FlatDisc(b, "cockpit_dial", face_c, e1, e2, 0.9f * r, segments);
  if (dial == Dial::kGauge) {
    const auto angle = [](float fraction) { return 225.0f - 270.0f * fraction; };
    for (int k = 0; k < 10; ++k) {
      tick("cockpit_marking", angle(static_cast<float>(k) / 9.0f), 0.62f, 0.84f,
           k % 3 == 0 ? 0.0024f : 0.0015f);
    }
    // The green band from 45 to 80 % of the scale, amber on to 88 %, in short chords.
    for (int k = 0; k < 5; ++k) {
      const float from = 0.45f + 0.43f * static_cast<float>(k) / 5.0f;
      const float to = 0.45f + 0.43f * static_cast<float>(k + 1) / 5.0f;
      const Vec3 p0 = OnCircle(band, e1, e2, 0.78f * r, angle(from) * kDegToRad);
      const Vec3 p1 = OnCircle(band, e1, e2, 0.78f * r, angle(to) * kDegToRad);
      FlatBar(b, k < 4 ? "cockpit_arc_green" : "cockpit_lamp_amber", p0, p1, n, 0.0022f);
    }
    needle("cockpit_marking", angle(reading), -0.15f, 0.74f, 0.0015f);
    return;
  }
  for (int k = 0; k < 12; ++k) {
    tick("cockpit_marking", 30.0f * static_cast<float>(k), 0.64f, 0.84f,
         k % 3 == 0 ? 0.0024f : 0.0015f);
  }
  if (dial == Dial::kHeading) {
    needle("cockpit_symbol", 90.0f, 0.5f, 0.62f, 0.0022f);  // lubber mark
    needle("cockpit_symbol", 90.0f - 360.0f * reading, -0.55f, 0.55f, 0.0018f);
    return;
  }
  needle("cockpit_marking", 90.0f - 360.0f * reading, -0.15f, 0.74f, 0.0015f);
}

// A window frame member along path: an oval section width_m across, depth_m deep, the
// depth along the line of sight from the pilot's eye so that it shows him its narrow side.
void AddFrameMember(MeshBuilder* b, const std::vector<Vec3>& path, float width_m, float depth_m) {
  constexpr int kPoints = 6;
  std::vector<Ring> rings;
  for (size_t i = 0; i < path.size(); ++i) {
    const Vec3 t = (path[std::min(i + 1, path.size() - 1)] - path[i > 0 ? i - 1 : 0]).normalized();
    Vec3 view = path[i] - kPilotEye_m;
    view = (view - view.dot(t) * t).normalized();
    const Vec3 side = t.cross(view);
    Ring ring;
    for (int k = 0; k < kPoints; ++k) {
      const float a = 2.0f * kPi * static_cast<float>(k) / static_cast<float>(kPoints);
      ring.push_back(path[i] + 0.5f * width_m * std::cos(a) * side +
                     0.5f * depth_m * std::sin(a) * view);
    }
    rings.push_back(ring);
  }
  b->Loft(
      rings, [](int, int, const Vec3&) { return std::string("cockpit_frame"); }, true, true);
}

// A windscreen pillar at lateral offset z: from the roof edge forward along the inside of
// the hull and down the nose, ending out of sight below the glareshield.
std::vector<Vec3> PillarPath(float z) {
  constexpr float kInset_m = 0.045f, kLowest_m = 1.45f;
  std::vector<Vec3> skin;
  for (float x = 5.12f; x < 6.8f; x += 0.002f) {
    const float y = HullTopAt(x, z);
    if (y < kLowest_m) break;
    // Closely spaced round the nose, where the pilot sees the pillar curve; sparse along
    // the roof, out of his sight above.
    const float spacing_m = x > 5.9f ? 0.12f : 0.3f;
    if (skin.empty() || (Vec3(x, y, z) - skin.back()).norm() >= spacing_m) {
      skin.emplace_back(x, y, z);
    }
  }
  if (skin.empty())
    throw std::logic_error("pillar at z = " + std::to_string(z) + " is below the sills");
  skin.emplace_back(skin.back().x(), 1.25f, z);  // the foot, hidden behind the glareshield
  std::vector<Vec3> path;
  for (size_t i = 0; i < skin.size(); ++i) {
    const Vec3 t = skin[std::min(i + 1, skin.size() - 1)] - skin[i > 0 ? i - 1 : 0];
    const Vec3 inward = Vec3(-t.y(), t.x(), 0.0f).normalized();  // t runs forward and down
    Vec3 p = skin[i] - kInset_m * inward;
    p.z() = std::copysign(std::max(std::abs(z) - 0.5f * kInset_m, 0.0f), z);
    path.push_back(p);
  }
  return path;
}

// The cockpit seen from the pilot's seat: instrument panel under a glareshield, windscreen
// pillars, the side sills and walls below them. It sits inside the hull (hidden from
// outside); the cockpit camera draws it instead of the hull.
void AddCockpit(MeshBuilder* b) {
  // The glareshield: a matte hood with a rounded lip 0.63 m ahead of the eye, 21-24 deg
  // below the body axis (the touchdown point is 12 deg below it on the glide slope), its
  // top sloping down forwards almost along the line of sight so that it shows as a band.
  constexpr float kLipX_m = 5.58f, kLipY_m = 1.685f, kLipRadius_m = 0.018f;
  {
    std::vector<std::pair<float, float>> section;  // (x, y) around the hood
    for (int k = 0; k <= 6; ++k) {                 // the lip: from its top, round towards the pilot
      const float a = kPi * (0.5f + static_cast<float>(k) / 6.0f);
      section.emplace_back(kLipX_m + kLipRadius_m * std::cos(a),
                           kLipY_m + kLipRadius_m * std::sin(a));
    }
    section.emplace_back(5.72f, kLipY_m - kLipRadius_m);  // under the hood, to the panel
    section.emplace_back(5.86f, 1.58f);
    section.emplace_back(5.86f, 1.6f);
    std::vector<Ring> rings;  // the ends against the cabin walls
    for (const float side : {-1.0f, 1.0f}) {
      Ring ring;
      for (const auto& [x, y] : section) {
        ring.emplace_back(x, y, side * (HullHalfWidthAt(x, y) - 0.045f));
      }
      rings.push_back(ring);
    }
    b->Loft(
        rings, [](int, int, const Vec3&) { return std::string("cockpit_glareshield"); }, true,
        true);
  }
  // The panel under the hood, its face tilted back 20 deg.
  constexpr float kTilt_rad = 20.0f * kPi / 180.0f;
  PanelFace face;
  face.top = Vec3(5.69f, kLipY_m - kLipRadius_m, 0.0f);
  face.up = Vec3(std::sin(kTilt_rad), std::cos(kTilt_rad), 0.0f);
  face.normal = Vec3(-std::cos(kTilt_rad), std::sin(kTilt_rad), 0.0f);
  Mat3 panel_axes;  // the box's x into the panel, y up its face, z to starboard
  panel_axes.col(0) = -face.normal;
  panel_axes.col(1) = face.up;
  panel_axes.col(2) = Vec3::UnitZ();
  constexpr float kPanelHeight_m = 0.62f, kPanelThickness_m = 0.04f;
  b->Box("cockpit_panel",
         face.At(0.5f * kPanelHeight_m, 0.0f) - 0.5f * kPanelThickness_m * face.normal,
         Vec3(0.5f * kPanelThickness_m, 0.5f * kPanelHeight_m, 0.96f), panel_axes);
  // Each pilot's instruments on a raised plate: the basic T (airspeed, attitude, altitude
  // over turn, heading, vertical speed) between engine and rotor gauges.
  constexpr float kRow1_m = 0.085f, kRow2_m = 0.195f, kPlateRaise_m = 0.006f;
  for (const float seat_z : {-0.45f, 0.45f}) {
    b->Box("cockpit_plate", face.At(0.17f, seat_z) + 0.5f * kPlateRaise_m * face.normal,
           Vec3(0.5f * kPlateRaise_m, 0.16f, 0.255f), panel_axes);
    const Vec3 raise = kPlateRaise_m * face.normal;
    const float columns[5] = {-0.205f, -0.105f, 0.0f, 0.105f, 0.205f};
    const Dial row1[5] = {Dial::kGauge, Dial::kGauge, Dial::kAttitude, Dial::kClock, Dial::kGauge};
    const Dial row2[5] = {Dial::kClock, Dial::kClock, Dial::kHeading, Dial::kClock, Dial::kGauge};
    for (int i = 0; i < 5; ++i) {
      const float z = seat_z + columns[i];
      const float r = i == 2 ? 0.046f : (i == 0 || i == 4 ? 0.036f : 0.042f);
      const float reading = 0.55f + 0.13f * static_cast<float>(i) + 0.1f * seat_z;  // varied
      AddInstrument(b, face, face.At(kRow1_m, z) + raise, r, row1[i], std::fmod(reading, 1.0f));
      AddInstrument(b, face, face.At(kRow2_m, z) + raise, r, row2[i],
                    std::fmod(reading + 0.37f, 1.0f));
    }
    // Outboard, a standby gauge over a radio control head with two frequency windows.
    const float out_z = seat_z + std::copysign(0.375f, seat_z);
    AddInstrument(b, face, face.At(kRow1_m, out_z), 0.034f, Dial::kGauge, 0.6f);
    const Vec3 radio = face.At(kRow2_m, out_z);
    b->Box("cockpit_plate", radio + 0.008f * face.normal, Vec3(0.008f, 0.04f, 0.095f), panel_axes);
    for (const float dz : {-0.045f, 0.045f}) {
      const Vec3 window = radio + 0.0165f * face.normal + dz * Vec3::UnitZ() + 0.012f * face.up;
      face.Rect(b, "cockpit_dial", window, 0.036f, 0.011f);
      for (int digit = 0; digit < 5; ++digit) {
        const float d = 0.013f * (static_cast<float>(digit) - 2.0f);
        face.Rect(b, "cockpit_lamp_amber", window + 0.0005f * face.normal + d * Vec3::UnitZ(),
                  0.0035f, 0.006f);
      }
      b->Frustum("cockpit_bezel",
                 radio + 0.016f * face.normal + dz * Vec3::UnitZ() - 0.02f * face.up,
                 radio + 0.03f * face.normal + dz * Vec3::UnitZ() - 0.02f * face.up, 0.011f, 0.009f,
                 8, true);  // tuning knob
    }
  }
  // The centre: warning lights across the top, then the engines' and rotor's gauges.
  for (int i = 0; i < 6; ++i) {
    const Vec3 c = face.At(0.05f, -0.125f + 0.05f * static_cast<float>(i)) + 0.002f * face.normal;
    face.Rect(b, i == 1 || i == 4 ? "cockpit_lamp_amber" : "cockpit_lamp_green", c, 0.018f, 0.01f);
  }
  for (int i = 0; i < 3; ++i) {
    const float z = 0.1f * (static_cast<float>(i) - 1.0f);
    AddInstrument(b, face, face.At(0.115f, z), 0.032f, Dial::kGauge, 0.62f);  // both engines
    AddInstrument(b, face, face.At(0.205f, z), 0.032f, Dial::kGauge, 0.5f + 0.6f * z);
  }

  // Windscreen pillars: centre and corners, up the nose's curve to the roof.
  for (const float z : {0.0f, -0.78f, 0.78f}) AddFrameMember(b, PillarPath(z), 0.045f, 0.05f);
  // The roof edge above the windscreen, following the hull's curve across.
  std::vector<Vec3> roof;
  for (int i = 0; i <= 8; ++i) {
    const float z = 0.8f * (static_cast<float>(i) / 4.0f - 1.0f);
    roof.emplace_back(5.12f, HullTopAt(5.12f, z) - 0.06f, z);
  }
  AddFrameMember(b, roof, 0.06f, 0.06f);
  // Below the side windows: a slim sill along the hull and the cabin wall under it, which
  // the view to the right takes in beside the panel.
  for (const float side : {-1.0f, 1.0f}) {
    constexpr float kSill_m = 1.6f, kWallBottom_m = 1.05f, kInset_m = 0.04f;
    std::vector<Vec3> sill;
    for (const float x : Stations(6.42f, 4.9f, 0.19f)) {
      sill.emplace_back(x, kSill_m, side * (HullHalfWidthAt(x, kSill_m) - kInset_m));
    }
    AddFrameMember(b, sill, 0.035f, 0.05f);
    for (size_t i = 0; i + 1 < sill.size(); ++i) {
      const auto wall = [&](size_t j, float y) {
        return Vec3(sill[j].x(), y, side * (HullHalfWidthAt(sill[j].x(), y) - kInset_m));
      };
      b->FlatQuad("cockpit_wall", wall(i, kSill_m - 0.015f), wall(i + 1, kSill_m - 0.015f),
                  wall(i + 1, kWallBottom_m), wall(i, kWallBottom_m),
                  Vec3(sill[i].x(), 1.3f, side * 2.0f));
    }
    // The wall rises beside the panel to the glareshield's end, so that the panel meets it.
    const Vec3 outboard(5.6f, 1.64f, side * 2.0f);
    const auto cheek = [&](float x, float y) {
      return Vec3(x, y, side * (HullHalfWidthAt(x, y) - kInset_m));
    };
    b->FlatQuad("cockpit_wall", cheek(5.4f, kSill_m - 0.015f), cheek(5.86f, kSill_m - 0.015f),
                cheek(5.86f, 1.6f), cheek(kLipX_m, kLipY_m + kLipRadius_m), outboard);
    b->FlatTriangle("cockpit_wall", cheek(5.4f, kSill_m - 0.015f),
                    cheek(kLipX_m, kLipY_m + kLipRadius_m), cheek(5.4f, kLipY_m + kLipRadius_m),
                    outboard);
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
      // The cockpit is lit by the sun as if it stood outside, so its dark surfaces are
      // darker than paint would be: the interior's own shade is not modelled. All matte
      // but the pillars: the glossy shader over the panel cost ~0.7 ms a frame (bench_render).
      {"cockpit_glareshield", Vec3(0.012f, 0.012f, 0.013f), 1.0f, Vec3::Zero(), 0.95f},
      {"cockpit_panel", Vec3(0.014f, 0.015f, 0.017f), 1.0f, Vec3::Zero(), 0.85f},
      {"cockpit_plate", Vec3(0.022f, 0.024f, 0.027f), 1.0f, Vec3::Zero(), 0.8f},
      {"cockpit_wall", Vec3(0.03f, 0.032f, 0.034f), 1.0f, Vec3::Zero(), 0.9f},
      {"cockpit_frame", Vec3(0.018f, 0.019f, 0.021f), 1.0f, Vec3::Zero(), 0.6f},
      {"cockpit_bezel", Vec3(0.09f, 0.09f, 0.095f), 1.0f, Vec3::Zero(), 0.8f},
      {"cockpit_dial", Vec3(0.004f, 0.004f, 0.004f), 1.0f, Vec3(0.003f, 0.004f, 0.004f), 0.8f},
      {"cockpit_marking", Vec3(0.5f, 0.5f, 0.47f), 1.0f, Vec3(0.04f, 0.04f, 0.037f), 0.8f},
      {"cockpit_arc_green", Vec3(0.02f, 0.25f, 0.04f), 1.0f, Vec3(0.005f, 0.06f, 0.01f), 0.8f},
      {"cockpit_symbol", Vec3(0.6f, 0.35f, 0.02f), 1.0f, Vec3(0.06f, 0.03f, 0.0f), 0.8f},
      {"cockpit_adi_sky", Vec3(0.06f, 0.12f, 0.3f), 1.0f, Vec3(0.01f, 0.02f, 0.05f), 0.8f},
      {"cockpit_adi_ground", Vec3(0.12f, 0.06f, 0.02f), 1.0f, Vec3(0.02f, 0.01f, 0.003f), 0.8f},
      {"cockpit_lamp_green", Vec3(0.01f, 0.05f, 0.01f), 1.0f, Vec3(0.01f, 0.08f, 0.02f), 0.8f},
      {"cockpit_lamp_amber", Vec3(0.06f, 0.03f, 0.0f), 1.0f, Vec3(0.1f, 0.045f, 0.0f), 0.8f},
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
