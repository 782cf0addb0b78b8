// Cameras: where the viewer stands for each frame, computed from the interpolated flight
// state alone (so a frame depends only on its time). World frame as in math.h.
//
//   chase    behind, above and to starboard, following the aircraft
//   side     abeam to starboard, perpendicular to the approach plane: the report's
//            altitude-vs-range view, downrange to the right
//   tower    fixed at the control tower's cab beside the runway, tracking and zooming
//   approach fixed on the ground beside the threshold, looking up the glide slope at the
//            incoming aircraft, tracking and zooming
//   cockpit  the pilot's eye, looking along the body axis and down at the runway ahead
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/camera_kind.h"
#include "render/flight_log.h"
#include "render/math.h"

namespace vtol::render {

// The aircraft's placement: its c.g. (the model origin) and pitch.
struct AircraftPose {
  Vec3f cg_m = Vec3f::Zero();
  float theta_rad = 0.0f;  // nose-up positive: a rotation about +Z (starboard)

  Mat4f ModelToWorld() const;
};

// The log's x is downrange and h the altitude of the c.g. above the runway (the simulation's
// tyres are 2 m below the c.g., vehicles/yhc-1a.toml [gear], as the model's are): the pose needs
// no offset, and a landed helicopter logs h = 2 m.
AircraftPose PoseFromSample(const FlightSample& sample);

struct Camera {
  Vec3f eye_m = Vec3f::Zero();
  Mat4f view = Mat4f::Identity();        // world to eye (GL convention, looking down -Z)
  Mat4f projection = Mat4f::Identity();  // reversed-Z perspective (see math.h)
  bool inside_aircraft = false;          // the cockpit: draw the cockpit, not the hull

  Mat4f ViewProjection() const { return projection * view; }
  // The pixel (x right, y down from the top-left, pixel centres at +0.5) where a world
  // point appears, or nothing when it is behind the camera.
  std::optional<Vec2f> ProjectToPixel(const Vec3f& world_m, int width_px, int height_px) const;
};

Camera MakeCamera(CameraKind kind, const AircraftPose& pose, float aspect);

// A camera at eye looking at target (up: +Y unless given), vertical field of view fov_y_rad.
Camera MakeLookAtCamera(const Vec3f& eye_m, const Vec3f& target_m, float fov_y_rad, float aspect,
                        const Vec3f& up = Vec3f::UnitY());

}  // namespace vtol::render
