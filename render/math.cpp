#include "render/math.h"

#include <cmath>

namespace vtol::render {

Mat4f LookAt(const Vec3f& eye, const Vec3f& target, const Vec3f& up) {
  const Vec3f forward = (target - eye).normalized();
  const Vec3f right = forward.cross(up).normalized();
  const Vec3f true_up = right.cross(forward);
  Mat4f view = Mat4f::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -true_up.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Mat4f PerspectiveReversedZ(float fov_y_rad, float aspect, float near_m) {
  const float f = 1.0f / std::tan(0.5f * fov_y_rad);
  Mat4f projection = Mat4f::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  // z_clip = near, w_clip = -z_eye: depth = near / -z_eye, 1 at the near plane, 0 at infinity.
  projection(2, 3) = near_m;
  projection(3, 2) = -1.0f;
  return projection;
}

Mat4f Rotation(const Vec3f& axis, float angle_rad) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisf(angle_rad, axis.normalized()).toRotationMatrix();
  return m;
}

Mat4f Translation(const Vec3f& offset) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 1>(0, 3) = offset;
  return m;
}

}  // namespace vtol::render
