// The first half of the classifier's features: one Kinect v1 frame -> the user's pose
// normalised for position, heading and body size, with the estimates it needs measured from
// the frames as they come (no calibration pose). docs/classifier.md gives every formula;
// the runtime repeats them in fixed point, so everything here is causal, per frame, and
// needs only +, *, sqrt, reciprocal and comparisons.
//
// The pose is the direction of eleven bones (unit vectors, turned to the user's heading).
// A direction does not change with where the user stands, how tall they are or how long
// their limbs are, so people of any build give the same numbers for the same posture; it
// measured better than joint positions relative to the hips divided by a body size, on
// both MSR Action3D and UTKinect (docs/classifier.md "Measured").
//
// What the real data taught (classifier-findings.md, docs/classifier.md "Defects"):
//   - HipCenter, Spine and ShoulderCenter are mostly inferred and HipCenter sits ~10 cm
//     behind the hips: none of them is used. The root is the midpoint of the two hips, the
//     trunk runs from there to the midpoint of the shoulders.
//   - Frames can be all zeros (NotTracked everywhere) or jump by more than a metre:
//     such a frame is refused and the previous pose is held; after `max_hold_frames` refused
//     frames in a row the body is forgotten (a new visitor starts fresh).
//   - Single joints (feet, hands) fly off for a frame or two: hands and feet are not used,
//     a bone direction is a unit vector whatever a joint does, and body-size updates that
//     disagree with the running estimate by more than a factor of two are ignored.
#pragma once

#include <array>
#include <cstddef>

#include "model/geometry.h"
#include "model/recording.h"

namespace puppet::trainer {

// The bones whose directions form the pose, in this order (pose_bone_names()).
constexpr std::size_t kPoseBones = 11;
constexpr std::size_t kPoseValues = 3 * kPoseBones;
const std::array<const char*, kPoseBones>& pose_bone_names();

struct BodyNormaliserSettings {
  double size_frames = 64;           // body size: running mean, then an EMA of this length
  double heading_frames = 4;         // heading: EMA length of the lateral vector
  double root_jump_mm = 1000;        // a root step larger than this (in one frame) is a defect
  std::size_t max_hold_frames = 15;  // refused frames in a row before the body is forgotten
  double min_bone_mm = 20;           // a shorter bone has no direction: the last one is kept
};

class BodyNormaliser {
 public:
  explicit BodyNormaliser(const BodyNormaliserSettings& settings = {});

  void reset();
  // Takes one frame (Kinect v1 joint order). Returns true when the frame was accepted; a
  // refused frame leaves pose(), root_mm() and the estimates as they were.
  bool step(const formats::UserFrame& frame);

  bool has_body() const { return has_body_; }    // a frame was accepted since the last reset
  bool restarted() const { return restarted_; }  // the last step began a new body
  // x y z of each bone's unit direction in the user's frame: x from the user's left to
  // right, y up, z = x cross y, the user's backward (camera +Z for a user facing the sensor).
  const std::array<double, kPoseValues>& pose() const { return pose_; }
  const formats::Vec3& root_mm() const { return root_; }  // camera space
  double body_size_mm() const { return size_; }
  // Unit lateral direction (user's left -> right) in the camera's horizontal plane (x, z).
  double heading_x() const { return heading_x_; }
  double heading_z() const { return heading_z_; }
  // v (camera space) turned about the vertical so the lateral direction is +x; y untouched.
  formats::Vec3 to_body(const formats::Vec3& v) const;

 private:
  void update_size(const formats::UserFrame& frame);
  void update_heading(const formats::UserFrame& frame);
  void update_pose(const formats::UserFrame& frame);

  BodyNormaliserSettings settings_;
  bool has_body_ = false;
  bool restarted_ = false;
  std::size_t refused_in_row_ = 0;
  std::size_t size_samples_ = 0;
  double size_ = 0;
  double lateral_x_ = 0, lateral_z_ = 0;  // smoothed lateral vector (mm)
  double heading_x_ = 1, heading_z_ = 0;
  formats::Vec3 root_;
  std::array<double, kPoseValues> pose_{};
};

// The body size of one frame: the mean length of ten bones (both upper arms, forearms,
// thighs and shins, the shoulder line, and mid-hips to mid-shoulders), mm. 0 when an end
// of one of them is NotTracked.
double frame_body_size_mm(const formats::UserFrame& frame);

}  // namespace puppet::trainer
