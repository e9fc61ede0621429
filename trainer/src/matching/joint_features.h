// The per-joint quantities each method compares.
//
// Paper: the bone direction in the body frame, betweenness in the tree, and the position
// along the part from the nearest branching joint (part_positions.h).
//
// Default: the same betweenness; directions in a canonical pose, so rest poses compare (an
// arm hanging down, a T-pose arm and a dog's foreleg all become "down the limb"): each
// limb's bones are turned by the rotation that takes the limb's girdle-to-tip axis to
// straight down, and the axis' bones by the one that takes the trunk (pelvis to front
// girdle) to straight up; the position is, on the body axis, the axis coordinate a / 2
// (tail -0.5 .. pelvis 0 .. front girdle 0.5 .. head 1), and in a limb, the length from its
// girdle to the joint over that plus the joint's longest descent.
#pragma once

#include "matching/similarity.h"

namespace puppet::trainer {

JointFeatures paper_features(const RigGraph& graph, const BodyPlan& plan);
JointFeatures default_features(const RigGraph& graph, const BodyPlan& plan);

// Body coordinates (left, up, forward) of a root-space vector.
Eigen::Vector3d to_body(const BodyPlan& plan, const Eigen::Vector3d& v);

}  // namespace puppet::trainer
