// Between the data model and the runtime's C types: a user frame in, the character's
// skeleton and poses out, as the writers (BVH, glTF, CSV) take them.
#pragma once

#include <string>
#include <vector>

#include "model/motion.h"
#include "model/recording.h"
#include "model/skeleton.h"
#include "puppet/puppet.h"

namespace puppet::drivers::cli {

// A Kinect v1 frame (20 joints) for the runtime: positions rounded to whole millimetres, a
// non-finite or out-of-int32 coordinate makes its joint not tracked; the user is present when
// any joint is tracked or inferred.
puppet_user_frame to_runtime_frame(const formats::UserFrame& frame);

// Refuses a recording the runtime cannot take: another joint set than Kinect v1, or no
// frames. `path` names it in the message.
void require_kinect_v1(const formats::Recording& r, const std::string& path);

// The clip file of toolchains/firmware (what the example firmware carries in flash): each
// frame as 264 bytes, the 60 positions as little-endian int32, then the 20 tracking states,
// user_present and 3 zero bytes; nothing else.
constexpr std::size_t kClipFrameBytes = 264;
std::string clip_file_bytes(const std::vector<puppet_user_frame>& frames);

// The model's character as the data model has it: names, parents, rest offsets (mm) and
// rotations, end sites.
formats::Skeleton character_skeleton(const puppet_instance* instance, const std::string& name);

// The character's motion, one pose per step, at the model's frame rate.
class MotionRecorder {
 public:
  MotionRecorder(const formats::Skeleton& skeleton, double fps);
  // Appends the pose the runtime gave (rotations for every joint, root translation).
  void add(const puppet_character_pose& pose);
  const formats::Motion& motion() const { return motion_; }
  const std::vector<int>& classes() const { return classes_; }

 private:
  const formats::Skeleton& skeleton_;
  formats::Motion motion_;
  std::vector<int> classes_;
};

}  // namespace puppet::drivers::cli
