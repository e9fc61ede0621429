// Forward kinematics: local joint transforms to positions and rotations in the skeleton's
// root space (the space the root's translation is given in), millimetres.
//
//   R_world(j) = R_world(parent) * R_local(j)
//   p_world(j) = p_world(parent) + R_world(parent) * t_local(j)
//
// with t_local the joint's translation in the motion frame (its rest offset when the
// motion does not animate it) and, for the root, p_world = t_local, R_world = R_local.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::trainer {

struct Pose {
  std::vector<Eigen::Vector3d> position;     // per joint, millimetres
  std::vector<Eigen::Quaterniond> rotation;  // per joint, world (root-space) rotation
};

// One frame of a motion. The motion must belong to the skeleton (same joint count).
Pose forward_kinematics(const formats::Skeleton& skeleton, const formats::Motion& motion,
                        std::size_t frame);
// The skeleton's rest pose (offsets and rest rotations).
Pose rest_pose(const formats::Skeleton& skeleton);

}  // namespace puppet::trainer
