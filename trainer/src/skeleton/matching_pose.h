// The pose a rig is matched in. Its rest pose, unless that pose is not a body: Bandai Namco's
// and the dog mocap's BVH OFFSETs point along local +X with identity rest rotations, so the
// "rest" skeleton is folded onto a line or a plane. Candidates are the rest pose and the
// stillest frame of the first clip (least joint motion relative to the root between
// neighbouring frames); the matcher keeps the rest pose unless it is degenerate or the frame
// shows more of the body plan (more mirror-image limb pairs: matcher.cpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::trainer {

struct MatchingPose {
  std::vector<Eigen::Vector3d> positions;  // per skeleton joint, mm
  std::string source;                      // "rest pose" or "clip 'Walk' frame 12"
};

// True when the joints lie (nearly) on one line: the second principal spread is below 5 %
// of the first.
bool is_degenerate_pose(const std::vector<Eigen::Vector3d>& positions);

// The rest pose first, then (when there is a clip) its stillest standing frame, then up to
// eight standing frames spread over the clip.
std::vector<MatchingPose> matching_poses(const formats::Skeleton& skeleton,
                                         const std::vector<formats::Motion>& clips);

}  // namespace puppet::trainer
