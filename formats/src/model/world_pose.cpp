#include "model/world_pose.h"

#include <stdexcept>
#include <string>

namespace puppet::formats {

WorldPose world_pose(const Skeleton& skeleton, const Motion& motion, std::size_t frame) {
  if (motion.joint_count != skeleton.size()) {
    throw std::invalid_argument("clip '" + motion.name + "' has " +
                                std::to_string(motion.joint_count) + " joints, skeleton '" +
                                skeleton.name + "' has " + std::to_string(skeleton.size()));
  }
  if (frame >= motion.frame_count()) {
    throw std::out_of_range("frame " + std::to_string(frame) + " of clip '" + motion.name + "' (" +
                            std::to_string(motion.frame_count()) + " frames)");
  }
  const std::size_t n = skeleton.size();
  WorldPose pose;
  std::vector<Quat>& rotation = pose.rotation;
  std::vector<Vec3>& position = pose.position;
  rotation.resize(n);
  position.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Quat r = normalized(motion.rotation(frame, j));
    const Vec3& t = motion.translation(frame, j);
    const int parent = skeleton.joints[j].parent;
    if (parent < 0) {
      rotation[j] = r;
      position[j] = t;
    } else {
      const auto p = static_cast<std::size_t>(parent);
      rotation[j] = rotation[p] * r;
      position[j] = position[p] + rotate(rotation[p], t);
    }
  }
  return pose;
}

}  // namespace puppet::formats
