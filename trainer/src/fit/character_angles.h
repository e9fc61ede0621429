// The character's angle parameters: each joint's local rotation relative to its rest
// rotation, q_rel = rest^-1 * q_local (taken with w >= 0), as the rotation vector
// v = log(q_rel): three channels per joint (x, y, z of the joint's rest frame), radians.
// The inverse is q_local = rest * exp(v). docs/fit.md gives the formulas.
#pragma once

#include <string>
#include <vector>

#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::trainer {

constexpr int kCharacterChannelsPerJoint = 3;

// The rotation vector of a rotation (the quaternion is normalised and taken with w >= 0, so
// |v| <= pi); smooth through the identity.
void rotation_log(const formats::Quat& q, double v[3]);
// The unit quaternion of a rotation vector, smooth through v = 0.
formats::Quat rotation_exp(const double v[3]);

// 3 per joint, joint-major: element 3 j + axis. Throws std::invalid_argument when the motion
// is not of this skeleton (joint count) or the frame is out of range.
std::vector<double> character_channels(const formats::Skeleton& skeleton,
                                       const formats::Motion& motion, std::size_t frame);

// The local rotation for channels v of a joint: rest * exp(v).
formats::Quat character_rotation(const formats::Joint& joint, const double v[3]);

// "Ear.x", "Ear.y", "Ear.z"; axis 0..2.
std::string character_channel_name(const formats::Skeleton& skeleton, int joint, int axis);
// 0, 1, 2 for "x", "y", "z"; -1 otherwise.
int character_axis(const std::string& name);

}  // namespace puppet::trainer
