// A synthetic Kinect v1 user for the fit tests: the canonical rest pose, posed by rotating
// a joint's subtree about the joint, and made into frames and recordings.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "model/recording.h"

namespace puppet::test {

// The canonical rest pose (skeleton/canonical_user.h) in kv1 order, mm.
std::vector<Eigen::Vector3d> rest_positions();

// Every joint below `joint` (not the joint itself) turned by `rotation` about the joint.
void rotate_below(std::vector<Eigen::Vector3d>& positions, int joint,
                  const Eigen::Matrix3d& rotation);
// Every joint turned by `rotation` about `centre`.
void rotate_all(std::vector<Eigen::Vector3d>& positions, const Eigen::Vector3d& centre,
                const Eigen::Matrix3d& rotation);

formats::UserFrame frame_of(const std::vector<Eigen::Vector3d>& positions, double time_s = 0);
formats::Recording recording_of(const std::vector<formats::UserFrame>& frames);

// The torso frame of the rest pose: columns -X, +Y, -Z (a user facing the sensor).
Eigen::Matrix3d rest_torso();

}  // namespace puppet::test
