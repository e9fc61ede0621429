// Position of each joint along its part, as the paper defines it: the length along the
// chain from the branching joint the joint hangs from (its nearest ancestor with more than
// one child, or the root) to the joint, over the length of that chain from the same base to
// its end (continuing through the joint's longest descending branch to a leaf).
#pragma once

#include <vector>

#include "skeleton/rig_graph.h"

namespace puppet::trainer {

// Per joint in [0, 1]; 0 for the root and for joints on a chain of zero length.
std::vector<double> part_positions(const RigGraph& graph);

}  // namespace puppet::trainer
