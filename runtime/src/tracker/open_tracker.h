// Opening a tracker file: every check before any use (models/TRACKER-FORMAT.md,
// "Validation"). The container's checks (container/open_container.h), then the sections in
// order: settings (every field in its range), joints (the Kinect v1 tree, the mirror an
// involution that keeps the tree, bandwidths, bone bounds), trees (back to back), nodes
// (each tree in preorder, every split's next inside its subtree, no path longer than
// max_tree_depth, probes within +-4000 mm), leaves and votes (back to back, parts, joints
// increasing, weights, offsets), the depth table. Any byte string either opens or is refused
// with a status and a message; no byte outside [bytes, bytes + size) is read.
#pragma once

#include <stddef.h>

#include "container/problem.h"
#include "tracker/tracker_view.h"

namespace puppet::rt::tracker {

using container::Problem;

// True and `view` filled when the file is valid; false with `problem` filled otherwise.
bool open_tracker(const void* bytes, size_t size, TrackerView* view, Problem* problem);

}  // namespace puppet::rt::tracker
