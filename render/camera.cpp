#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace vtol::render {
namespace {

// The near plane: close enough for the cockpit view's rotor blades, and with reversed-Z
// float depth the far range costs no precision.
constexpr float kNear_m = 0.3f;
// The control tower cab (see the airfield generator), and the height of the eye in it.
const Vec3f kTowerEye_m(597.0f, 22.5f, -296.0f);
// The approach camera: on a 3 m mast 5 m short of the threshold (x = -90 m, see the
// airfield generator) and 45 m to starboard, 15 m beyond the shoulder. Off the centreline
// the aircraft never passes over it: it flies by 45 m abeam and the camera pans round after
// it (no flip, never looking up through the vertical). Starboard, the sun's side
// (frame_renderer's Lighting), lights the side of the aircraft it sees.
const Vec3f kApproachEye_m(-95.0f, 3.0f, 45.0f);
// Pilot's eye in the body frame relative to the c.g.: right seat, 1.2 m above the cabin
// floor, behind the windscreen (see the helicopter generator).
const Vec3f kPilotEye_body_m(5.55f, -0.05f, 0.45f);

// A tracking camera's zoom: the vertical field of view that spans 2 * half_height_m at the
// aircraft's distance, so the aircraft keeps one size on the screen, within a lens's range.
float TrackingFovY(float distance_m, float half_height_m, float min_fov_deg, float max_fov_deg) {
  return std::clamp(2.0f * std::atan(half_height_m / distance_m), DegToRad(min_fov_deg),
                    DegToRad(max_fov_deg));
}

}  // namespace

Mat4f AircraftPose::ModelToWorld() const {
  return Translation(cg_m) * Rotation(Vec3f::UnitZ(), theta_rad);
}

AircraftPose PoseFromSample(const FlightSample& sample) {
  AircraftPose pose;
  pose.cg_m = Vec3f(static_cast<float>(sample.x_m), static_cast<float>(sample.h_m), 0.0f);
  pose.theta_rad = DegToRad(static_cast<float>(sample.theta_deg));
  return pose;
}

std::optional<Vec2f> Camera::ProjectToPixel(const Vec3f& world_m, int width_px,
                                            int height_px) const {
  const Vec4f clip = ViewProjection() * Vec4f(world_m.x(), world_m.y(), world_m.z(), 1.0f);
  if (clip.w() <= 0.0f) return std::nullopt;
  const float ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return Vec2f((ndc_x * 0.5f + 0.5f) * static_cast<float>(width_px),
               (0.5f - ndc_y * 0.5f) * static_cast<float>(height_px));
}

Camera MakeCamera(CameraKind kind, const AircraftPose& pose, float aspect) {
  const Vec3f up = Vec3f::UnitY();
  const Vec3f& cg = pose.cg_m;
  Camera camera;
  float fov_y_rad = DegToRad(45.0f);
  switch (kind) {
    case CameraKind::kChase: {
      // Behind, above and off to starboard: the aircraft in three-quarter view with the
      // runway beyond it. The eye never goes below 3 m, so it stays above the grass.
      camera.eye_m = cg + Vec3f(-30.0f, 8.0f, 17.0f);
      camera.eye_m.y() = std::max(camera.eye_m.y(), 3.0f);
      camera.view = LookAt(camera.eye_m, cg + Vec3f(22.0f, -5.0f, 0.0f), up);
      fov_y_rad = DegToRad(42.0f);
      break;
    }
    case CameraKind::kSide: {
      // 95 m abeam to starboard at the aircraft's height, looking along -Z so that x
      // (downrange) increases to the right of the picture, as in the report's plots.
      camera.eye_m = Vec3f(cg.x(), std::max(cg.y(), 2.0f), 95.0f);
      camera.view = LookAt(camera.eye_m, Vec3f(cg.x(), camera.eye_m.y(), 0.0f), up);
      fov_y_rad = DegToRad(24.0f);
      break;
    }
    case CameraKind::kTower: {
      // A cameraman in the tower: tracks the aircraft and zooms to keep ~80 m of sky around
      // it in the frame, between a 1 deg telephoto and a 50 deg wide angle. The approach
      // starts 4.1 km away, nearly nose-on (the tower is 4 deg off the approach line there):
      // at the 3 deg the telephoto once stopped at, its 15 m rotor width was ~50 px of 720;
      // 1 deg holds 80 m of frame out to 4.6 km, ~140 px.
      camera.eye_m = kTowerEye_m;
      camera.view = LookAt(camera.eye_m, cg, up);
      fov_y_rad = TrackingFovY((cg - camera.eye_m).norm(), 40.0f, 1.0f, 50.0f);
      break;
    }
    case CameraKind::kApproach: {
      // Looking up the glide slope from beside the threshold, tracking the c.g. and
      // zooming to keep 60 m of sky around the aircraft: about 180 px of 720 for its
      // 15.2 m rotor discs seen head-on. The 1 deg telephoto holds that out to 3.4 km, the
      // approach's start; the 45 deg wide angle takes over inside ~72 m, as it flies by.
      camera.eye_m = kApproachEye_m;
      camera.view = LookAt(camera.eye_m, cg, up);
      fov_y_rad = TrackingFovY((cg - camera.eye_m).norm(), 30.0f, 1.0f, 45.0f);
      break;
    }
    case CameraKind::kCockpit: {
      // The pilot looks 12 deg below the body axis: on the 6 deg glide slope the touchdown
      // point sits near the middle of the view, the ground below it down to the panel.
      const Mat4f body = pose.ModelToWorld();
      const Vec4f eye =
          body * Vec4f(kPilotEye_body_m.x(), kPilotEye_body_m.y(), kPilotEye_body_m.z(), 1.0f);
      camera.eye_m = eye.head<3>();
      const float look_rad = pose.theta_rad - DegToRad(12.0f);
      const Vec3f forward(std::cos(look_rad), std::sin(look_rad), 0.0f);
      camera.view = LookAt(camera.eye_m, camera.eye_m + forward, up);
      camera.inside_aircraft = true;
      fov_y_rad = DegToRad(55.0f);
      break;
    }
  }
  camera.projection = PerspectiveReversedZ(fov_y_rad, aspect, kNear_m);
  return camera;
}

Camera MakeLookAtCamera(const Vec3f& eye_m, const Vec3f& target_m, float fov_y_rad, float aspect,
                        const Vec3f& up) {
  Camera camera;
  camera.eye_m = eye_m;
  camera.view = LookAt(eye_m, target_m, up);
  camera.projection = PerspectiveReversedZ(fov_y_rad, aspect, kNear_m);
  return camera;
}

}  // namespace vtol::render
