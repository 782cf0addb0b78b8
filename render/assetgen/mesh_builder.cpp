#include "render/assetgen/mesh_builder.h"

#include <cmath>

namespace vtol::assetgen {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void Push(std::vector<float>* v, const Vec3& p) {
  v->push_back(p.x());
  v->push_back(p.y());
  v->push_back(p.z());
}

}  // namespace

void MeshBuilder::Triangle(const std::string& material, const Vec3& a, const Vec3& b, const Vec3& c,
                           const Vec3& na, const Vec3& nb, const Vec3& nc) {
  Primitive& p = primitives_[material];
  Push(&p.positions, a);
  Push(&p.positions, b);
  Push(&p.positions, c);
  Push(&p.normals, na);
  Push(&p.normals, nb);
  Push(&p.normals, nc);
}

void MeshBuilder::OrientedTriangle(const std::string& material, const Vec3& a, const Vec3& b,
                                   const Vec3& c, const Vec3& na, const Vec3& nb, const Vec3& nc,
                                   const Vec3& outward) {
  if ((b - a).cross(c - a).dot(outward) >= 0.0f) {
    Triangle(material, a, b, c, na, nb, nc);
  } else {
    Triangle(material, a, c, b, na, nc, nb);
  }
}

void MeshBuilder::FlatTriangle(const std::string& material, Vec3 a, Vec3 b, Vec3 c,
                               const Vec3& inside) {
  Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() < 1e-14f) return;  // degenerate: nothing to draw
  if (n.dot((a + b + c) / 3.0f - inside) < 0.0f) {
    std::swap(b, c);
    n = -n;
  }
  n.normalize();
  Triangle(material, a, b, c, n, n, n);
}

void MeshBuilder::FlatQuad(const std::string& material, const Vec3& a, const Vec3& b, const Vec3& c,
                           const Vec3& d, const Vec3& inside) {
  FlatTriangle(material, a, b, c, inside);
  FlatTriangle(material, a, c, d, inside);
}

void MeshBuilder::Box(const std::string& material, const Vec3& center, const Vec3& half,
                      const Mat3& rot) {
  Vec3 corner[8];
  for (int i = 0; i < 8; ++i) {
    const Vec3 local((i & 1 ? 1.0f : -1.0f) * half.x(), (i & 2 ? 1.0f : -1.0f) * half.y(),
                     (i & 4 ? 1.0f : -1.0f) * half.z());
    corner[i] = center + rot * local;
  }
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    FlatQuad(material, corner[f[0]], corner[f[1]], corner[f[2]], corner[f[3]], center);
  }
}

void MeshBuilder::Beam(const std::string& material, const Vec3& a, const Vec3& b, float width) {
  const Vec3 along = (b - a).normalized();
  const Vec3 helper = std::abs(along.z()) < 0.9f ? Vec3::UnitZ() : Vec3::UnitX();
  Mat3 rot;
  rot.col(0) = along;
  rot.col(1) = helper.cross(along).normalized();
  rot.col(2) = along.cross(rot.col(1));
  Box(material, 0.5f * (a + b), Vec3(0.5f * (b - a).norm(), 0.5f * width, 0.5f * width), rot);
}

void MeshBuilder::Frustum(const std::string& material, const Vec3& p0, const Vec3& p1, float r0,
                          float r1, int segments, bool caps) {
  const Vec3 axis = (p1 - p0).normalized();
  const Vec3 helper = std::abs(axis.y()) < 0.9f ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 u = axis.cross(helper).normalized();
  const Vec3 v = axis.cross(u);
  // The side normal tilts along the axis by the cone's slope.
  const float length = (p1 - p0).norm();
  const float slope = (r0 - r1) / length;
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(segments);
    const Vec3 d0 = std::cos(a0) * u + std::sin(a0) * v;
    const Vec3 d1 = std::cos(a1) * u + std::sin(a1) * v;
    const Vec3 n0 = (d0 + slope * axis).normalized();
    const Vec3 n1 = (d1 + slope * axis).normalized();
    const Vec3 a = p0 + r0 * d0, b = p0 + r0 * d1, c = p1 + r1 * d1, d = p1 + r1 * d0;
    const Vec3 outward = d0 + d1;
    if (r0 > 0.0f) OrientedTriangle(material, a, b, c, n0, n1, n1, outward);
    if (r1 > 0.0f) OrientedTriangle(material, a, c, d, n0, n1, n0, outward);
    if (caps) {
      const Vec3 mid = 0.5f * (p0 + p1);
      if (r0 > 0.0f) FlatTriangle(material, p0, a, b, mid);
      if (r1 > 0.0f) FlatTriangle(material, p1, d, c, mid);
    }
  }
}

void MeshBuilder::Disc(const std::string& material, const Vec3& c, float r, int segments,
                       bool two_sided) {
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(segments);
    const Vec3 p0 = c + r * Vec3(std::cos(a0), 0.0f, std::sin(a0));
    const Vec3 p1 = c + r * Vec3(std::cos(a1), 0.0f, std::sin(a1));
    FlatTriangle(material, c, p0, p1, c - Vec3::UnitY());
    if (two_sided) FlatTriangle(material, c, p0, p1, c + Vec3::UnitY());
  }
}

void MeshBuilder::Loft(
    const std::vector<Ring>& rings,
    const std::function<std::string(int station, int k, const Vec3& centre)>& material_of,
    bool cap_start, bool cap_end) {
  const int stations = static_cast<int>(rings.size());
  const int points = static_cast<int>(rings.front().size());
  // Ring centres orient the normals outwards whatever order the points go round in.
  std::vector<Vec3> centers(rings.size(), Vec3::Zero());
  for (int s = 0; s < stations; ++s) {
    for (const Vec3& p : rings[s]) centers[s] += p;
    centers[s] /= static_cast<float>(points);
  }
  // Vertex normals: the average of the four faces around each grid vertex.
  std::vector<std::vector<Vec3>> normal(rings.size(), std::vector<Vec3>(points, Vec3::Zero()));
  const auto at = [&](int s, int k) -> const Vec3& { return rings[s][(k + points) % points]; };
  for (int s = 0; s < stations; ++s) {
    for (int k = 0; k < points; ++k) {
      const Vec3 along = at(std::min(s + 1, stations - 1), k) - at(std::max(s - 1, 0), k);
      const Vec3 around = at(s, k + 1) - at(s, k - 1);
      Vec3 n = along.cross(around);
      if (n.dot(at(s, k) - centers[s]) < 0.0f) n = -n;
      normal[s][k] = n.normalized();
    }
  }
  for (int s = 0; s + 1 < stations; ++s) {
    for (int k = 0; k < points; ++k) {
      const int k1 = (k + 1) % points;
      const Vec3 &a = at(s, k), &b = at(s, k1), &c = at(s + 1, k1), &d = at(s + 1, k);
      const Vec3 centre = 0.25f * (a + b + c + d);
      const std::string material = material_of(s, k, centre);
      const Vec3 outward = normal[s][k] + normal[s][k1] + normal[s + 1][k1] + normal[s + 1][k];
      OrientedTriangle(material, a, b, c, normal[s][k], normal[s][k1], normal[s + 1][k1], outward);
      OrientedTriangle(material, a, c, d, normal[s][k], normal[s + 1][k1], normal[s + 1][k],
                       outward);
    }
  }
  const auto cap = [&](int s, const Vec3& inside) {
    for (int k = 0; k < points; ++k) {
      FlatTriangle(material_of(s, k, centers[s]), centers[s], at(s, k), at(s, k + 1), inside);
    }
  };
  if (cap_start) cap(0, centers[std::min(1, stations - 1)]);
  if (cap_end) cap(stations - 1, centers[std::max(stations - 2, 0)]);
}

Ring SuperellipseRing(float x_m, float y_bottom, float y_top, float half_width, float exponent,
                      int points, float z_center) {
  Ring ring;
  ring.reserve(static_cast<size_t>(points));
  const float y_mid = 0.5f * (y_top + y_bottom);
  const float half_height = 0.5f * (y_top - y_bottom);
  for (int k = 0; k < points; ++k) {
    const float a = 2.0f * kPi * static_cast<float>(k) / static_cast<float>(points);
    const float c = std::cos(a), s = std::sin(a);
    const float power = 2.0f / exponent;
    const float z = half_width * std::copysign(std::pow(std::abs(c), power), c);
    const float y = half_height * std::copysign(std::pow(std::abs(s), power), s);
    ring.emplace_back(x_m, y_mid + y, z_center + z);
  }
  return ring;
}

Mat3 RotX(float angle_rad) {
  return Eigen::AngleAxisf(angle_rad, Vec3::UnitX()).matrix();
}
Mat3 RotY(float angle_rad) {
  return Eigen::AngleAxisf(angle_rad, Vec3::UnitY()).matrix();
}
Mat3 RotZ(float angle_rad) {
  return Eigen::AngleAxisf(angle_rad, Vec3::UnitZ()).matrix();
}

}  // namespace vtol::assetgen
