// A validated tracker file, read in place: typed views of its sections. open_tracker
// (open_tracker.h) fills one only after every check has passed, so code holding a
// TrackerView may follow any index the file stores (a node's next, a leaf's votes, a vote's
// joint) without checking again, and walk any tree knowing it ends within tree_depth nodes.
#pragma once

#include <stdint.h>

#include "container/open_container.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {

struct TrackerView {
  container::Container file;
  const TrackerSettings* settings = nullptr;
  const TrackerJoint* joints = nullptr;  // kJointCount
  const TreeEntry* trees = nullptr;
  uint32_t tree_count = 0;
  const TreeNode* nodes = nullptr;
  uint32_t node_count = 0;
  const TreeLeaf* leaves = nullptr;
  uint32_t leaf_count = 0;
  const JointVote* votes = nullptr;
  uint32_t vote_count = 0;
  const uint16_t* depth_table = nullptr;  // kRawValues
  uint32_t tree_depth = 0;  // nodes on the longest root-to-leaf path (<= max_tree_depth)
};

}  // namespace puppet::rt::tracker
