// Rig helpers (IK targets, pole targets, foot-roll controls) are bones with no body around
// them: without a mesh, they show as joints that float away from where they hang. Two
// structural signs, measured on the rest pose against the rig's median bone length m:
//   - a leaf whose bone is longer than 4 m (pole targets in front of the knees);
//   - a subtree whose own extent is small next to the jump that reaches it: the bone from
//     its parent is longer than 3 m and than 4 times the subtree's longest descent (an IK
//     chain at the foot, hung from the armature's origin).
// Either way the subtree holds at most a quarter of the joints. A limb, tail or head never
// looks like this: the bone into it is shorter than what hangs
// from it. End sites are never helpers (they are shape, not controls).
#pragma once

#include <string>
#include <vector>

#include "skeleton/rig_graph.h"

namespace puppet::trainer {

// Graph indices of the joints that root a helper subtree (their descendants go with them).
std::vector<int> find_helper_bones(const RigGraph& graph);

}  // namespace puppet::trainer
