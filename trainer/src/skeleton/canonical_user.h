// A rest pose for a built-in user joint set, so a Kinect user can be matched like any rig:
// an adult of standard proportions (1.75 m; bone lengths after Winter's segment tables),
// standing, arms hanging slightly abducted (10 degrees), feet forward. Kinect camera
// space as the SDK defines it: +Y up, the user facing the sensor (-Z), so the user's left
// is -X. Arms down rather than a T-pose: it is how people stand in front of a kiosk, and
// the default matcher compares limbs in a canonical pose anyway (docs/matching.md).
#pragma once

#include "model/joint_sets.h"
#include "model/skeleton.h"

namespace puppet::trainer {

// Joints parent-before-child (Kinect v2's SpineShoulder moves ahead of the joints under it),
// offsets in mm, identity rest rotations, body frame up +Y / forward -Z.
// Throws std::invalid_argument for a joint set without a canonical pose (not built in).
formats::Skeleton canonical_user_skeleton(const formats::JointSet& set);

}  // namespace puppet::trainer
