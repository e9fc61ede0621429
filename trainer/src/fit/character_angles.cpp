#include "fit/character_angles.h"

#include <cmath>
#include <stdexcept>

namespace puppet::trainer {

void rotation_log(const formats::Quat& q_in, double v[3]) {
  formats::Quat q = formats::normalized(q_in);
  if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};  // the same rotation, the short way round
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  // angle / sin(angle / 2) with angle = 2 atan2(s, w); atan2 keeps it accurate as s -> 0,
  // where it tends to 2 / w. s = 0 exactly is the identity.
  const double factor = s > 0 ? 2 * std::atan2(s, q.w) / s : 2.0;
  v[0] = q.x * factor;
  v[1] = q.y * factor;
  v[2] = q.z * factor;
}

formats::Quat rotation_exp(const double v[3]) {
  const double theta = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  // sin(theta / 2) / theta, by its series below 1e-4 rad (next term below 1e-18).
  const double k = theta < 1e-4 ? 0.5 - theta * theta / 48 : std::sin(theta / 2) / theta;
  return {std::cos(theta / 2), v[0] * k, v[1] * k, v[2] * k};
}

std::vector<double> character_channels(const formats::Skeleton& skeleton,
                                       const formats::Motion& motion, std::size_t frame) {
  if (motion.joint_count != skeleton.size()) {
    throw std::invalid_argument("motion '" + motion.name + "' has " +
                                std::to_string(motion.joint_count) + " joints, skeleton '" +
                                skeleton.name + "' " + std::to_string(skeleton.size()));
  }
  if (frame >= motion.frame_count()) {
    throw std::invalid_argument("motion '" + motion.name + "': frame " + std::to_string(frame) +
                                " of " + std::to_string(motion.frame_count()));
  }
  std::vector<double> channels(kCharacterChannelsPerJoint * skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const formats::Quat relative =
        formats::conjugate(formats::normalized(skeleton.joints[j].rest_rotation)) *
        motion.rotation(frame, j);
    rotation_log(relative, &channels[kCharacterChannelsPerJoint * j]);
  }
  return channels;
}

formats::Quat character_rotation(const formats::Joint& joint, const double v[3]) {
  return formats::normalized(joint.rest_rotation) * rotation_exp(v);
}

std::string character_channel_name(const formats::Skeleton& skeleton, int joint, int axis) {
  static const char* const axes[] = {"x", "y", "z"};
  if (axis < 0 || axis >= kCharacterChannelsPerJoint) {
    throw std::invalid_argument("character channel axis " + std::to_string(axis));
  }
  return skeleton.joints.at(static_cast<std::size_t>(joint)).name + "." +
         axes[static_cast<std::size_t>(axis)];
}

int character_axis(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  return -1;
}

}  // namespace puppet::trainer
