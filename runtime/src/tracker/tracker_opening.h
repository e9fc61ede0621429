// The state the checks of open_tracker share (one file per group of checks): the opened
// container, what has been accepted so far, and the problem to fill. Private to tracker/.
#pragma once

#include <stdint.h>

#include "container/open_container.h"
#include "tracker/open_tracker.h"
#include "tracker/tracker_sections.h"

namespace puppet::rt::tracker {

struct Opening {
  TrackerView view;  // view.file is the opened container; the rest is filled step by step
  Problem* problem = nullptr;

  // The section, which must be there with `count` records; refuses otherwise.
  bool require(uint32_t id, uint32_t count, container::SectionBytes* out) {
    return container::require_section(tracker_container(), view.file, id, count, out, problem);
  }
  // Starts a message "section 4 (nodes): ".
  Problem& refuse_in(uint32_t id) { return container::refuse_in(tracker_container(), id, problem); }
};

// Each returns false (with the problem filled) at the first thing wrong. open_tracker runs
// them in this order; each relies on what the ones before it accepted.
bool check_settings(Opening& o);
bool check_joints(Opening& o);
bool check_trees(Opening& o);   // the tree table and the nodes
bool check_leaves(Opening& o);  // the leaves and their votes
bool check_depth_table(Opening& o);

}  // namespace puppet::rt::tracker
