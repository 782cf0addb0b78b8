// Small linear-algebra helpers on top of Eigen for the renderer's world frame:
// X downrange along the runway axis (the log's x_m), Y up (altitude), Z to starboard
// (right when looking downrange). Right-handed; GL camera conventions (looks down -Z).
#pragma once

#include <Eigen/Geometry>

namespace vtol::render {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Vec4f = Eigen::Vector4f;
using Mat3f = Eigen::Matrix3f;
using Mat4f = Eigen::Matrix4f;

inline constexpr float kPi = 3.14159265358979323846f;
inline float DegToRad(float deg) {
  return deg * kPi / 180.0f;
}

// A view matrix placing the camera at eye, looking at target, with up as the vertical hint.
Mat4f LookAt(const Vec3f& eye, const Vec3f& target, const Vec3f& up);

// A reversed-Z perspective projection with an infinite far plane: depth 1 at the near
// plane and 0 at infinity (GL_ZERO_TO_ONE clip control). With a float depth buffer this
// keeps centimetre-thin runway markings from z-fighting kilometres away.
Mat4f PerspectiveReversedZ(float fov_y_rad, float aspect, float near_m);

// Rotation by angle_rad about a unit axis, as a 4x4 affine matrix.
Mat4f Rotation(const Vec3f& axis, float angle_rad);
Mat4f Translation(const Vec3f& offset);

}  // namespace vtol::render
