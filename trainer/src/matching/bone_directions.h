// The direction of each joint's bone (parent -> joint), unit length. A zero-length bone
// (the joint sits on its parent, as CMU's LHipJoint or lowerback do) borrows the direction
// toward its nearest descendant that is not coincident with it; the root's direction is the
// one toward its nearest non-coincident descendant too. A joint with nothing to point at
// gets the zero vector, which every direction term treats as "no information".
#pragma once

#include <Eigen/Core>
#include <vector>

#include "skeleton/rig_graph.h"

namespace puppet::trainer {

// `coincident_mm`: distances at or below this count as the same point.
std::vector<Eigen::Vector3d> bone_directions(const RigGraph& graph, double coincident_mm);

// A tolerance for "the same point" that scales with the rig: 0.1 % of its extent.
double coincidence_tolerance(const RigGraph& graph);

}  // namespace puppet::trainer
