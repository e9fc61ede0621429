// A clip: per-frame local rotations and translations of every joint of one skeleton,
// sampled at a fixed rate. Frame-major storage: element (frame f, joint j) is at
// f * joint_count + j. Translations are in millimetres; a joint whose translation the
// source does not animate holds its rest offset, so joint 0's translation is the root
// trajectory.
#pragma once

#include <string>
#include <vector>

#include "model/geometry.h"
#include "model/skeleton.h"

namespace puppet::formats {

struct Motion {
  std::string name;
  double fps = 30;
  std::size_t joint_count = 0;
  std::vector<Quat> rotations;     // local rotation (absolute, not relative to rest)
  std::vector<Vec3> translations;  // local translation, millimetres

  std::size_t frame_count() const { return joint_count ? rotations.size() / joint_count : 0; }
  double duration_s() const { return frame_count() > 1 ? (frame_count() - 1) / fps : 0; }
  const Quat& rotation(std::size_t frame, std::size_t joint) const {
    return rotations[frame * joint_count + joint];
  }
  Quat& rotation(std::size_t frame, std::size_t joint) {
    return rotations[frame * joint_count + joint];
  }
  const Vec3& translation(std::size_t frame, std::size_t joint) const {
    return translations[frame * joint_count + joint];
  }
  Vec3& translation(std::size_t frame, std::size_t joint) {
    return translations[frame * joint_count + joint];
  }
  // `frames` frames, every joint at its rest transform.
  static Motion rest_pose(const Skeleton& skeleton, std::size_t frames, double fps);
};

// A character as a file gives it: one skeleton and its clips by name.
struct Character {
  Skeleton skeleton;
  std::vector<Motion> clips;

  const Motion* find_clip(const std::string& name) const;
};

// Splits "file.glb#Walk" into ("file.glb", "Walk"); the clip is "" without a '#'.
struct ClipRef {
  std::string file;
  std::string clip;
};
ClipRef parse_clip_ref(const std::string& ref);

}  // namespace puppet::formats
