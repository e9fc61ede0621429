#include "model/motion.h"

namespace puppet::formats {

Motion Motion::rest_pose(const Skeleton& skeleton, std::size_t frames, double fps) {
  Motion m;
  m.fps = fps;
  m.joint_count = skeleton.size();
  m.rotations.reserve(frames * m.joint_count);
  m.translations.reserve(frames * m.joint_count);
  for (std::size_t f = 0; f < frames; ++f) {
    for (const Joint& j : skeleton.joints) {
      m.rotations.push_back(j.rest_rotation);
      m.translations.push_back(j.offset);
    }
  }
  return m;
}

const Motion* Character::find_clip(const std::string& name) const {
  for (const Motion& m : clips) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

ClipRef parse_clip_ref(const std::string& ref) {
  auto hash = ref.rfind('#');
  if (hash == std::string::npos) return {ref, ""};
  return {ref.substr(0, hash), ref.substr(hash + 1)};
}

}  // namespace puppet::formats
