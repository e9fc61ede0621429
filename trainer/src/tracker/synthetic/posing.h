// Poses for synthetic depth: Kinect v1 joints moved between frames and bodies.
//
// A pose is kept "facing": the hip centre at the origin, +Y up, the person turned to face
// the sensor (their right toward +X, their front toward -Z), as camera space has it for a
// person straight in front of a level sensor. Retargeting keeps every bone's direction and
// gives it the body's length; placing turns the person about the vertical, stands them on
// the floor in front of a sensor at some height and tilt, and gives their joints in that
// sensor's camera space.
#pragma once

#include <array>

#include "tracker/body_parts.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/portable_trig.h"

namespace puppet::trainer::tracker::synthetic {

// The bone directions of `pose` with the lengths `bone_mm` (body_shape.h), from the hip
// centre out. A zero-length bone of the pose keeps its parent bone's direction.
Joints retarget(const Joints& pose, const std::array<double, 20>& bone_mm);

// The horizontal unit vector toward the person's right (from the shoulders and the hips);
// +X for a person facing the sensor.
formats::Vec3 rightward(const Joints& joints);

// The pose turned about the vertical through its hip centre to face the sensor, the hip
// centre moved to the origin.
Joints facing(const Joints& joints);

// Turned about the vertical through the origin: yaw > 0 turns the person toward their left
// (their right side comes toward the sensor).
Joints turned(const Joints& joints, SinCos yaw);

// The sensor: at `height_mm` above the floor, pitched down by `pitch` (a negative sine looks
// up). The world is level: +Y up, the floor at y = -height_mm, +Z ahead of the sensor.
struct SensorPose {
  double height_mm = 1000;
  SinCos pitch{};
  formats::Vec3 to_camera(const formats::Vec3& world) const;
  formats::Vec3 to_world(const formats::Vec3& camera) const;
  // The floor in camera space: dot(normal, p) + offset_mm = 0, the normal pointing up.
  formats::Vec3 floor_normal() const;
  double floor_offset_mm() const { return height_mm; }
};

// Where a facing pose goes: turned by `yaw`, its hip centre at `distance_mm` ahead of the
// sensor and `lateral_mm` along +X (world), standing with its lowest point on the floor.
struct Placement {
  SinCos yaw{};
  double distance_mm = 2500, lateral_mm = 0;
  SensorPose sensor;
};

// The joints in camera space of `body` posed by `facing_pose` (facing, already retargeted to
// the body) and placed. The lowest point of the body's solids touches the floor.
Joints place(const Joints& facing_pose, const BodyShape& body, const Placement& placement);

}  // namespace puppet::trainer::tracker::synthetic
