#include "skeleton/forward_kinematics.h"

#include <stdexcept>

#include "skeleton/eigen_view.h"

namespace puppet::trainer {

namespace {

template <class LocalRotation, class LocalTranslation>
Pose chain(const formats::Skeleton& skeleton, LocalRotation local_rotation,
           LocalTranslation local_translation) {
  const std::size_t n = skeleton.size();
  Pose pose;
  pose.position.resize(n);
  pose.rotation.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    Eigen::Quaterniond r = to_eigen(local_rotation(j)).normalized();
    Eigen::Vector3d t = to_eigen(local_translation(j));
    if (parent < 0) {
      pose.rotation[j] = r;
      pose.position[j] = t;
    } else {
      pose.rotation[j] = pose.rotation[parent] * r;
      pose.position[j] = pose.position[parent] + pose.rotation[parent] * t;
    }
  }
  return pose;
}

}  // namespace

Pose forward_kinematics(const formats::Skeleton& skeleton, const formats::Motion& motion,
                        std::size_t frame) {
  if (motion.joint_count != skeleton.size()) {
    throw std::invalid_argument("motion '" + motion.name + "' has " +
                                std::to_string(motion.joint_count) + " joints, skeleton '" +
                                skeleton.name + "' has " + std::to_string(skeleton.size()));
  }
  if (frame >= motion.frame_count()) {
    throw std::out_of_range("frame " + std::to_string(frame) + " of motion '" + motion.name +
                            "' (" + std::to_string(motion.frame_count()) + " frames)");
  }
  return chain(
      skeleton, [&](std::size_t j) { return motion.rotation(frame, j); },
      [&](std::size_t j) { return motion.translation(frame, j); });
}

Pose rest_pose(const formats::Skeleton& skeleton) {
  return chain(
      skeleton, [&](std::size_t j) { return skeleton.joints[j].rest_rotation; },
      [&](std::size_t j) { return skeleton.joints[j].offset; });
}

}  // namespace puppet::trainer
