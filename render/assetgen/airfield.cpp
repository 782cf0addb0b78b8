// The airfield scene: a 60 km square of terrain (the shader paints fields on the "grass"
// material), a 45 m x 1590 m runway from the threshold at x = -90 m, marked to ICAO
// practice (threshold bars, designation "09", centreline, the aiming point centred on the
// touchdown point x = 0, touchdown-zone bars, side stripes), runway and approach lights,
// a taxiway and apron, hangars and a tower, farmhouses, roads, trees for depth cues, and a
// windsock (windsock.cpp).
// Layers sit centimetres apart in height; the renderer's reversed-Z float depth resolves them.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "render/assetgen/models.h"

namespace vtol::assetgen {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kThresholdX_m = -90.0f;
constexpr float kRunwayEndX_m = 1500.0f;
constexpr float kRunwayHalfWidth_m = 22.5f;
constexpr float kAsphaltY_m = 0.02f;
constexpr float kPaintY_m = 0.04f;
constexpr float kWindsockX_m = -40.0f;
constexpr float kWindsockZ_m = -75.0f;  // 45 m beyond the shoulder, off the tower's line of sight

// A horizontal rectangle [x0, x1] x [z0, z1] at height y, facing up.
void FlatRect(MeshBuilder* b, const std::string& material, float x0, float x1, float z0, float z1,
              float y) {
  b->FlatQuad(material, Vec3(x0, y, z0), Vec3(x1, y, z0), Vec3(x1, y, z1), Vec3(x0, y, z1),
              Vec3(0.5f * (x0 + x1), y - 1.0f, 0.5f * (z0 + z1)));
}

// Uniform in [lo, hi) from the raw engine output: std distributions are not specified
// bit-for-bit across standard libraries, and the assets must regenerate identically.
float Uniform(std::mt19937* rng, float lo, float hi) {
  const float u = static_cast<float>((*rng)() >> 8) / 16777216.0f;
  return lo + (hi - lo) * u;
}

void AddTerrain(MeshBuilder* b) {
  // A grid rather than one quad keeps every triangle's interpolation well conditioned.
  constexpr float kHalf_m = 30000.0f, kCell_m = 2000.0f;
  for (float x = -kHalf_m; x < kHalf_m; x += kCell_m) {
    for (float z = -kHalf_m; z < kHalf_m; z += kCell_m) {
      FlatRect(b, "grass", x, x + kCell_m, z, z + kCell_m, 0.0f);
    }
  }
}

// A digit of the runway designation in a 7-segment style, its top toward +x (read by a
// pilot on approach); (x0, z_center) is the bottom centre, height along x, width along z.
void AddDigit(MeshBuilder* b, int digit, float x0, float z_center) {
  constexpr float kHeight_m = 9.0f, kWidth_m = 3.6f, kStroke_m = 0.9f;
  // Segments a (top), b (upper right), c (lower right), d (bottom), e (lower left),
  // f (upper left), g (middle), as on a 7-segment display.
  constexpr uint8_t kSegments[10] = {0x3F, 0x06, 0x5B, 0x4F, 0x66, 0x6D, 0x7D, 0x07, 0x7F, 0x6F};
  const uint8_t on = kSegments[digit];
  // Reading downrange, "left" is -z.
  const float left = z_center - 0.5f * kWidth_m, right = z_center + 0.5f * kWidth_m;
  const float bottom = x0, top = x0 + kHeight_m, mid = x0 + 0.5f * kHeight_m;
  const float s = kStroke_m, y = kPaintY_m;
  if (on & 0x01) FlatRect(b, "paint_white", top - s, top, left, right, y);
  if (on & 0x02) FlatRect(b, "paint_white", mid, top, right - s, right, y);
  if (on & 0x04) FlatRect(b, "paint_white", bottom, mid, right - s, right, y);
  if (on & 0x08) FlatRect(b, "paint_white", bottom, bottom + s, left, right, y);
  if (on & 0x10) FlatRect(b, "paint_white", bottom, mid, left, left + s, y);
  if (on & 0x20) FlatRect(b, "paint_white", mid, top, left, left + s, y);
  if (on & 0x40) FlatRect(b, "paint_white", mid - 0.5f * s, mid + 0.5f * s, left, right, y);
}

void AddRunway(MeshBuilder* b) {
  const float w = kRunwayHalfWidth_m;
  FlatRect(b, "asphalt", kThresholdX_m - 30.0f, kRunwayEndX_m + 30.0f, -w, w, kAsphaltY_m);
  FlatRect(b, "shoulder", kThresholdX_m - 30.0f, kRunwayEndX_m + 30.0f, -w - 7.5f, -w, 0.015f);
  FlatRect(b, "shoulder", kThresholdX_m - 30.0f, kRunwayEndX_m + 30.0f, w, w + 7.5f, 0.015f);
  // Threshold line and the twelve threshold bars ("piano keys").
  FlatRect(b, "paint_white", kThresholdX_m, kThresholdX_m + 1.8f, -w, w, kPaintY_m);
  for (int i = 0; i < 6; ++i) {
    const float z = 2.7f + 3.6f * static_cast<float>(i);
    for (const float side : {-1.0f, 1.0f}) {
      FlatRect(b, "paint_white", kThresholdX_m + 6.0f, kThresholdX_m + 36.0f, side * z - 0.9f,
               side * z + 0.9f, kPaintY_m);
    }
  }
  // Designation "09" (a runway heading 090).
  AddDigit(b, 0, kThresholdX_m + 48.0f, -3.0f);
  AddDigit(b, 9, kThresholdX_m + 48.0f, 3.0f);
  // Centreline: 30 m dashes, 20 m gaps, from past the numbers to the far end.
  for (float x = kThresholdX_m + 66.0f; x + 30.0f < kRunwayEndX_m - 20.0f; x += 50.0f) {
    FlatRect(b, "paint_white", x, x + 30.0f, -0.45f, 0.45f, kPaintY_m);
  }
  // Aiming-point blocks centred on the touchdown point x = 0.
  for (const float side : {-1.0f, 1.0f}) {
    FlatRect(b, "paint_white", -22.5f, 22.5f, side * 4.5f - (side < 0 ? 6.0f : 0.0f),
             side * 4.5f + (side > 0 ? 6.0f : 0.0f), kPaintY_m);
  }
  // Touchdown-zone bars: groups of 3, 2, 2, 1, 1 bars each side, every 150 m.
  const int bars_in_group[] = {3, 2, 2, 1, 1};
  for (int g = 0; g < 5; ++g) {
    const float x0 = 75.0f + 150.0f * static_cast<float>(g);
    for (int i = 0; i < bars_in_group[g]; ++i) {
      const float z = 5.4f + 3.3f * static_cast<float>(i);
      for (const float side : {-1.0f, 1.0f}) {
        FlatRect(b, "paint_white", x0, x0 + 22.5f, side * z - 0.9f, side * z + 0.9f, kPaintY_m);
      }
    }
  }
  // Side stripes along both edges.
  for (const float side : {-1.0f, 1.0f}) {
    FlatRect(b, "paint_white", kThresholdX_m, kRunwayEndX_m, side * (w - 1.5f) - 0.45f,
             side * (w - 1.5f) + 0.45f, kPaintY_m);
  }
  // End line.
  FlatRect(b, "paint_white", kRunwayEndX_m - 1.8f, kRunwayEndX_m, -w, w, kPaintY_m);
}

void AddLamp(MeshBuilder* b, const std::string& material, const Vec3& at, float size_m) {
  b->Box(material, at, Vec3(0.5f * size_m, 0.5f * size_m, 0.5f * size_m));
}

void AddLights(MeshBuilder* b) {
  // Runway edge lights every 60 m, green threshold bar, red end bar.
  for (float x = kThresholdX_m; x <= kRunwayEndX_m; x += 60.0f) {
    for (const float side : {-1.0f, 1.0f}) {
      AddLamp(b, "light_white", Vec3(x, 0.25f, side * (kRunwayHalfWidth_m + 1.5f)), 0.4f);
    }
  }
  for (float z = -kRunwayHalfWidth_m; z <= kRunwayHalfWidth_m + 0.01f; z += 3.0f) {
    AddLamp(b, "light_green", Vec3(kThresholdX_m - 1.0f, 0.25f, z), 0.4f);
    AddLamp(b, "light_red", Vec3(kRunwayEndX_m + 1.0f, 0.25f, z), 0.4f);
  }
  // Approach lights: a five-lamp bar every 30 m along the extended centreline out to 720 m
  // before the threshold, on poles, and a 30 m crossbar 300 m out.
  for (int i = 1; i <= 24; ++i) {
    const float x = kThresholdX_m - 30.0f * static_cast<float>(i);
    const float pole_m = 0.6f + 0.05f * static_cast<float>(i);
    b->Frustum("structure", Vec3(x, 0.0f, 0.0f), Vec3(x, pole_m, 0.0f), 0.08f, 0.08f, 6, false);
    b->Box("structure", Vec3(x, pole_m, 0.0f), Vec3(0.1f, 0.08f, 2.3f));
    for (int k = -2; k <= 2; ++k) {
      AddLamp(b, "light_approach", Vec3(x, pole_m + 0.25f, static_cast<float>(k)), 0.5f);
    }
    if (i == 10) {
      b->Box("structure", Vec3(x, pole_m, 0.0f), Vec3(0.1f, 0.08f, 15.2f));
      for (int k = 3; k <= 10; ++k) {
        for (const float side : {-1.0f, 1.0f}) {
          AddLamp(b, "light_approach", Vec3(x, pole_m + 0.25f, side * 1.5f * static_cast<float>(k)),
                  0.5f);
        }
      }
    }
  }
}

void AddTaxiwayAndApron(MeshBuilder* b) {
  constexpr float kTaxiZ_m = -180.0f;
  FlatRect(b, "asphalt", 250.0f, 1300.0f, kTaxiZ_m - 10.0f, kTaxiZ_m + 10.0f, kAsphaltY_m);
  for (const float x : {300.0f, 1200.0f}) {
    FlatRect(b, "asphalt", x - 10.0f, x + 10.0f, kTaxiZ_m + 10.0f, -kRunwayHalfWidth_m - 7.5f,
             kAsphaltY_m);
    FlatRect(b, "paint_yellow", x - 0.25f, x + 0.25f, kTaxiZ_m, -kRunwayHalfWidth_m, kPaintY_m);
  }
  FlatRect(b, "paint_yellow", 300.0f, 1200.0f, kTaxiZ_m - 0.25f, kTaxiZ_m + 0.25f, kPaintY_m);
  FlatRect(b, "concrete", 240.0f, 660.0f, -300.0f, kTaxiZ_m - 10.0f, kAsphaltY_m);
}

// A box building with a gable roof whose ridge runs along x.
void AddGableBuilding(MeshBuilder* b, const std::string& wall, const std::string& roof,
                      const Vec3& center, float length_m, float width_m, float wall_m,
                      float ridge_m) {
  b->Box(wall, Vec3(center.x(), 0.5f * wall_m, center.z()),
         Vec3(0.5f * length_m, 0.5f * wall_m, 0.5f * width_m));
  const float x0 = center.x() - 0.5f * length_m, x1 = center.x() + 0.5f * length_m;
  const float z0 = center.z() - 0.5f * width_m - 0.3f, z1 = center.z() + 0.5f * width_m + 0.3f;
  const float yr = wall_m + ridge_m;
  const Vec3 inside(center.x(), wall_m + 0.3f * ridge_m, center.z());
  b->FlatQuad(roof, Vec3(x0, wall_m, z0), Vec3(x1, wall_m, z0), Vec3(x1, yr, center.z()),
              Vec3(x0, yr, center.z()), inside);
  b->FlatQuad(roof, Vec3(x0, wall_m, z1), Vec3(x1, wall_m, z1), Vec3(x1, yr, center.z()),
              Vec3(x0, yr, center.z()), inside);
  b->FlatTriangle(wall, Vec3(x0, wall_m, z0), Vec3(x0, wall_m, z1), Vec3(x0, yr, center.z()),
                  inside);
  b->FlatTriangle(wall, Vec3(x1, wall_m, z0), Vec3(x1, wall_m, z1), Vec3(x1, yr, center.z()),
                  inside);
}

void AddBuildings(MeshBuilder* b, std::mt19937* rng) {
  // Three hangars facing the apron, their doors darker.
  for (int i = 0; i < 3; ++i) {
    const float x = 290.0f + 85.0f * static_cast<float>(i);
    AddGableBuilding(b, "hangar", "roof_metal", Vec3(x, 0.0f, -335.0f), 70.0f, 60.0f, 14.0f, 6.0f);
    b->Box("hangar_door", Vec3(x, 6.0f, -304.9f), Vec3(28.0f, 6.0f, 0.2f));
  }
  // Control tower: shaft, glazed cab, roof, mast.
  const Vec3 tower(600.0f, 0.0f, -300.0f);
  b->Box("concrete_wall", tower + Vec3(0.0f, 10.0f, 0.0f), Vec3(2.8f, 10.0f, 2.8f));
  b->Box("tower_glass", tower + Vec3(0.0f, 22.0f, 0.0f), Vec3(4.2f, 2.0f, 4.2f));
  b->Box("concrete_wall", tower + Vec3(0.0f, 24.3f, 0.0f), Vec3(4.8f, 0.3f, 4.8f));
  b->Frustum("structure", tower + Vec3(0.0f, 24.6f, 0.0f), tower + Vec3(0.0f, 29.0f, 0.0f), 0.1f,
             0.05f, 6, false);
  b->Box("brick", Vec3(640.0f, 4.0f, -340.0f), Vec3(30.0f, 4.0f, 12.0f));
  b->Box("roof_flat", Vec3(640.0f, 8.1f, -340.0f), Vec3(30.5f, 0.1f, 12.5f));
  for (int i = 0; i < 3; ++i) {
    const Vec3 c(720.0f + 14.0f * static_cast<float>(i), 0.0f, -330.0f);
    b->Frustum("tank", c, c + Vec3(0.0f, 7.0f, 0.0f), 5.0f, 5.0f, 24, true);
  }
  // Farmhouses scattered over the countryside, clear of the approach corridor.
  int placed = 0;
  while (placed < 40) {
    const float x = Uniform(rng, -6000.0f, 4000.0f), z = Uniform(rng, -4000.0f, 4000.0f);
    if (std::abs(z) < 300.0f || (x > 100.0f && x < 900.0f && z < -100.0f && z > -500.0f)) continue;
    const float length = Uniform(rng, 10.0f, 22.0f);
    AddGableBuilding(b, placed % 3 == 0 ? "barn" : "house_wall", "roof_tile", Vec3(x, 0.0f, z),
                     length, Uniform(rng, 8.0f, 12.0f), Uniform(rng, 3.0f, 6.0f), 3.5f);
    ++placed;
  }
}

void AddRoads(MeshBuilder* b) {
  FlatRect(b, "road", -12000.0f, 12000.0f, -424.0f, -416.0f, 0.01f);
  FlatRect(b, "road", -1604.0f, -1596.0f, -12000.0f, 12000.0f, 0.012f);
  FlatRect(b, "road", -4404.0f, -4396.0f, -12000.0f, 12000.0f, 0.012f);
  FlatRect(b, "road", 2600.0f, 2606.0f, -12000.0f, 12000.0f, 0.012f);
}

MeshBuilder MakeConifer() {
  MeshBuilder b;
  b.Frustum("bark", Vec3(0.0f, 0.0f, 0.0f), Vec3(0.0f, 2.5f, 0.0f), 0.25f, 0.2f, 5, false);
  b.Frustum("conifer", Vec3(0.0f, 1.5f, 0.0f), Vec3(0.0f, 7.0f, 0.0f), 2.4f, 0.0f, 7, false);
  b.Frustum("conifer", Vec3(0.0f, 4.5f, 0.0f), Vec3(0.0f, 10.0f, 0.0f), 1.7f, 0.0f, 7, false);
  return b;
}

// A rough crown: two frusta meeting at the widest ring, over a shallow cone below; its top
// a flat cap (top_radius_m > 0) or a point.
void AddBroadleafCrown(MeshBuilder* b, int segments, float top_radius_m) {
  b->Frustum("broadleaf", Vec3(0.0f, 2.5f, 0.0f), Vec3(0.0f, 6.0f, 0.0f), 1.8f, 3.6f, segments,
             false);
  b->Frustum("broadleaf", Vec3(0.0f, 6.0f, 0.0f), Vec3(0.0f, 10.0f, 0.0f), 3.6f, top_radius_m,
             segments, top_radius_m > 0.0f);
  b->Frustum("broadleaf", Vec3(0.0f, 2.5f, 0.0f), Vec3(0.0f, 2.4f, 0.0f), 1.8f, 0.0f, segments,
             false);
}

MeshBuilder MakeBroadleaf() {
  MeshBuilder b;
  b.Frustum("bark", Vec3(0.0f, 0.0f, 0.0f), Vec3(0.0f, 3.5f, 0.0f), 0.3f, 0.25f, 5, false);
  AddBroadleafCrown(&b, 8, 0.8f);
  return b;
}

// The far levels of detail (gpu_model.h, "@far"): the same outlines in a quarter or less of
// the triangles, for trees a few pixels tall; their trunks would be under a pixel wide.
MeshBuilder MakeFarConifer() {
  MeshBuilder b;
  b.Frustum("conifer", Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, 10.0f, 0.0f), 2.4f, 0.0f, 4, false);
  return b;
}

MeshBuilder MakeFarBroadleaf() {
  MeshBuilder b;
  AddBroadleafCrown(&b, 5, 0.0f);
  return b;
}

// The mesh indices of one kind of tree: its full detail and its far level of detail.
struct TreeMeshes {
  int near;
  int far;
};

// Trees: field-boundary treelines (on the shader's 250 m field grid) and loose clumps,
// as instances of two kinds of tree. None in the approach corridor or on the airfield.
// Each is a node "tree" placing its two levels of detail, children "tree@near" and
// "tree@far" (gpu_model.h).
void AddTrees(Node* root, std::mt19937* rng, TreeMeshes conifer, TreeMeshes broadleaf) {
  const auto blocked = [](float x, float z) {
    if (std::abs(z) < 130.0f) return true;                                    // approach corridor
    if (x > -1100.0f && x < 1800.0f && std::abs(z) < 200.0f) return true;     // runway strip
    if (x > 150.0f && x < 900.0f && z < -120.0f && z > -480.0f) return true;  // buildings
    if (std::abs(z + 420.0f) < 10.0f || std::abs(x + 1600.0f) < 10.0f ||
        std::abs(x + 4400.0f) < 10.0f || std::abs(x - 2603.0f) < 10.0f) {
      return true;  // roads
    }
    return false;
  };
  const auto plant = [&](float x, float z) {
    if (blocked(x, z)) return;
    Node tree;
    tree.name = "tree";
    tree.translation = Vec3(x, 0.0f, z);
    tree.rotation =
        Eigen::Quaternionf(Eigen::AngleAxisf(Uniform(rng, 0.0f, 2.0f * kPi), Vec3::UnitY()));
    const float s = Uniform(rng, 0.8f, 1.5f);
    tree.scale = Vec3(s, s * Uniform(rng, 0.85f, 1.2f), s);
    const TreeMeshes& kind = Uniform(rng, 0.0f, 1.0f) < 0.4f ? conifer : broadleaf;
    Node near, far;
    near.name = "tree@near";
    near.mesh = kind.near;
    far.name = "tree@far";
    far.mesh = kind.far;
    tree.children = {near, far};
    root->children.push_back(tree);
  };
  // Treelines along z = const field edges, broken into stretches.
  for (const float z : {-1500.0f, -750.0f, -500.0f, 250.0f, 500.0f, 1000.0f}) {
    for (float x = -6000.0f; x < 3500.0f; x += Uniform(rng, 16.0f, 34.0f)) {
      if (std::fmod(x + 6000.0f, 1000.0f) < 300.0f) continue;  // gaps between stretches
      plant(x, z + Uniform(rng, -3.0f, 3.0f));
    }
  }
  // Clumps scattered about.
  for (int clump = 0; clump < 45; ++clump) {
    const float cx = Uniform(rng, -6500.0f, 4000.0f), cz = Uniform(rng, -3000.0f, 3000.0f);
    const int count = 5 + static_cast<int>(Uniform(rng, 0.0f, 12.0f));
    for (int i = 0; i < count; ++i)
      plant(cx + Uniform(rng, -40.0f, 40.0f), cz + Uniform(rng, -40.0f, 40.0f));
  }
}

}  // namespace

Model MakeAirfield() {
  Model model;
  const Vec3 none = Vec3::Zero();
  model.materials = {
      {"grass", Vec3(0.09f, 0.16f, 0.04f), 1.0f, none, 0.95f},
      {"asphalt", Vec3(0.045f, 0.045f, 0.048f), 1.0f, none, 0.9f},
      {"shoulder", Vec3(0.11f, 0.105f, 0.09f), 1.0f, none, 0.9f},
      {"concrete", Vec3(0.2f, 0.2f, 0.19f), 1.0f, none, 0.9f},
      {"road", Vec3(0.06f, 0.06f, 0.065f), 1.0f, none, 0.9f},
      {"paint_white", Vec3(0.7f, 0.7f, 0.68f), 1.0f, none, 0.8f},
      {"paint_yellow", Vec3(0.75f, 0.5f, 0.02f), 1.0f, none, 0.8f},
      {"light_white", Vec3(1.0f, 1.0f, 0.9f), 1.0f, Vec3(1.0f, 0.95f, 0.8f), 0.5f},
      {"light_approach", Vec3(1.0f, 1.0f, 0.9f), 1.0f, Vec3(1.0f, 0.9f, 0.6f), 0.5f},
      {"light_green", Vec3(0.1f, 1.0f, 0.3f), 1.0f, Vec3(0.1f, 1.0f, 0.3f), 0.5f},
      {"light_red", Vec3(1.0f, 0.05f, 0.02f), 1.0f, Vec3(1.0f, 0.05f, 0.02f), 0.5f},
      {"structure", Vec3(0.05f, 0.05f, 0.05f), 1.0f, none, 0.6f},
      {"hangar", Vec3(0.3f, 0.33f, 0.36f), 1.0f, none, 0.7f},
      {"hangar_door", Vec3(0.12f, 0.14f, 0.16f), 1.0f, none, 0.7f},
      {"roof_metal", Vec3(0.18f, 0.2f, 0.22f), 1.0f, none, 0.5f},
      {"concrete_wall", Vec3(0.5f, 0.48f, 0.44f), 1.0f, none, 0.8f},
      {"tower_glass", Vec3(0.03f, 0.06f, 0.08f), 1.0f, none, 0.1f},
      {"brick", Vec3(0.3f, 0.1f, 0.06f), 1.0f, none, 0.9f},
      {"roof_flat", Vec3(0.12f, 0.12f, 0.12f), 1.0f, none, 0.9f},
      {"tank", Vec3(0.55f, 0.55f, 0.52f), 1.0f, none, 0.5f},
      {"house_wall", Vec3(0.55f, 0.48f, 0.36f), 1.0f, none, 0.9f},
      {"barn", Vec3(0.32f, 0.08f, 0.04f), 1.0f, none, 0.9f},
      {"roof_tile", Vec3(0.25f, 0.06f, 0.03f), 1.0f, none, 0.9f},
      {"bark", Vec3(0.08f, 0.05f, 0.03f), 1.0f, none, 0.9f},
      {"conifer", Vec3(0.02f, 0.06f, 0.025f), 1.0f, none, 0.9f},
      {"broadleaf", Vec3(0.05f, 0.1f, 0.02f), 1.0f, none, 0.9f},
  };
  std::mt19937 rng(20240601u);
  MeshBuilder terrain, runway, lights, buildings;
  AddTerrain(&terrain);
  AddRoads(&terrain);
  AddRunway(&runway);
  AddTaxiwayAndApron(&runway);
  AddLights(&lights);
  AddBuildings(&buildings, &rng);
  model.meshes.push_back({"terrain", std::move(terrain)});
  model.meshes.push_back({"runway", std::move(runway)});
  model.meshes.push_back({"lights", std::move(lights)});
  model.meshes.push_back({"buildings", std::move(buildings)});
  model.meshes.push_back({"conifer", MakeConifer()});
  model.meshes.push_back({"broadleaf", MakeBroadleaf()});
  model.meshes.push_back({"conifer_far", MakeFarConifer()});
  model.meshes.push_back({"broadleaf_far", MakeFarBroadleaf()});

  model.root.name = "airfield";
  for (int i = 0; i < 4; ++i) {
    Node node;
    node.name = model.meshes[static_cast<size_t>(i)].name;
    node.mesh = i;
    model.root.children.push_back(node);
  }
  AddTrees(&model.root, &rng, TreeMeshes{4, 6}, TreeMeshes{5, 7});
  // Port of the runway, on the tower's side, between the threshold and the touchdown
  // point: the side camera sees it over the threshold and at the hover, behind the
  // aircraft; the chase and tower cameras on the final approach.
  AddWindsock(&model, Vec3(kWindsockX_m, 0.0f, kWindsockZ_m));
  return model;
}

}  // namespace vtol::assetgen
