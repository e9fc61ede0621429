#include "tracker/open_tracker.h"

#include "tracker/tracker_opening.h"

namespace puppet::rt::tracker {

bool open_tracker(const void* bytes, size_t size, TrackerView* view, Problem* problem) {
  if (!problem) return false;
  if (!view) {
    problem->refuse(PUPPET_ERROR_NULL_ARGUMENT).add("no tracker given");
    return false;
  }
  Opening o;
  o.problem = problem;
  if (!container::open_container(tracker_container(), bytes, size, &o.view.file, problem)) {
    return false;
  }
  const bool ok = check_settings(o) && check_joints(o) && check_trees(o) && check_leaves(o) &&
                  check_depth_table(o);
  if (!ok) return false;
  problem->refuse(PUPPET_OK).add("ok");
  *view = o.view;
  return true;
}

}  // namespace puppet::rt::tracker
