// MeshBuilder: accumulates triangles per material for one node of a generated model, with
// helpers for the few shapes the models need (boxes, frusta, discs, lofted hulls).
// Faces wind counter-clockwise seen from outside; convex shapes take an interior point to
// orient themselves, so callers never think about winding.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace vtol::assetgen {

using Vec3 = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3f;

struct Material {
  std::string name;
  Vec3 color_linear{0.5f, 0.5f, 0.5f};  // glTF baseColorFactor (linear RGB)
  float alpha = 1.0f;
  Vec3 emissive{0.0f, 0.0f, 0.0f};
  float roughness = 0.8f;
};

struct Primitive {
  std::vector<float> positions;  // xyz per vertex, three vertices per triangle
  std::vector<float> normals;
};

// One ring of a loft: points around a cross-section, ordered consistently along stations.
using Ring = std::vector<Vec3>;

class MeshBuilder {
 public:
  void Triangle(const std::string& material, const Vec3& a, const Vec3& b, const Vec3& c,
                const Vec3& na, const Vec3& nb, const Vec3& nc);
  // A smooth triangle, wound so that its face normal points along `outward`.
  void OrientedTriangle(const std::string& material, const Vec3& a, const Vec3& b, const Vec3& c,
                        const Vec3& na, const Vec3& nb, const Vec3& nc, const Vec3& outward);
  // A flat triangle, flipped if needed so that its normal points away from `inside`.
  void FlatTriangle(const std::string& material, Vec3 a, Vec3 b, Vec3 c, const Vec3& inside);
  void FlatQuad(const std::string& material, const Vec3& a, const Vec3& b, const Vec3& c,
                const Vec3& d, const Vec3& inside);
  // An oriented box: centre, half extents along the rotated axes.
  void Box(const std::string& material, const Vec3& center, const Vec3& half, const Mat3& rot);
  void Box(const std::string& material, const Vec3& center, const Vec3& half) {
    Box(material, center, half, Mat3::Identity());
  }
  // A square-section beam of the given width from a to b.
  void Beam(const std::string& material, const Vec3& a, const Vec3& b, float width);
  // A frustum from p0 (radius r0) to p1 (radius r1), smooth sides, optional flat caps.
  void Frustum(const std::string& material, const Vec3& p0, const Vec3& p1, float r0, float r1,
               int segments, bool caps);
  // A flat disc of radius r centred on c, facing +Y (and -Y when two_sided).
  void Disc(const std::string& material, const Vec3& c, float r, int segments, bool two_sided);
  // A lofted surface through rings (same point count each), smooth normals, closed around;
  // `material_of(station, k, centre)` picks each quad's material. Ends capped when asked.
  void Loft(const std::vector<Ring>& rings,
            const std::function<std::string(int station, int k, const Vec3& centre)>& material_of,
            bool cap_start, bool cap_end);

  const std::map<std::string, Primitive>& primitives() const { return primitives_; }

 private:
  std::map<std::string, Primitive> primitives_;
};

// A superellipse cross-section in the plane x = x_m: half width `half_width` (along z),
// from y_bottom to y_top, exponent n (2 = ellipse, larger = boxier), `points` around.
Ring SuperellipseRing(float x_m, float y_bottom, float y_top, float half_width, float exponent,
                      int points, float z_center = 0.0f);

// Rotation matrices about the world axes.
Mat3 RotX(float angle_rad);
Mat3 RotY(float angle_rad);
Mat3 RotZ(float angle_rad);

}  // namespace vtol::assetgen
