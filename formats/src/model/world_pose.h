// Where a clip puts each joint: forward kinematics over the data model's own types, for
// puppet-run, which draws clips (kinect mimic) and must not need the trainer's Eigen
// (trainer/src/skeleton/forward_kinematics.h is the same chain for the trainer's math):
//
//   R_world(j) = R_world(parent) * R_local(j)
//   p_world(j) = p_world(parent) + R_world(parent) * t_local(j)
//
// in the skeleton's root space, millimetres; for the root, p_world = t_local.
#pragma once

#include <vector>

#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::formats {

struct WorldPose {
  std::vector<Vec3> position;  // per joint, millimetres
  std::vector<Quat> rotation;  // per joint, in the root space
};

// Frame `frame` of `motion`, which must belong to `skeleton` (the same joint count);
// std::invalid_argument or std::out_of_range otherwise.
WorldPose world_pose(const Skeleton& skeleton, const Motion& motion, std::size_t frame);

}  // namespace puppet::formats
