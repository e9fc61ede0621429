// The tracker's C API (puppet/tracker.h) but the frame itself (tracker_step.cpp).
#include <string.h>

#include "puppet/tracker.h"
#include "tracker/open_tracker.h"
#include "tracker/tracker_info.h"
#include "tracker/tracker_instance.h"

namespace tk = puppet::rt::tracker;

extern "C" {

puppet_status puppet_tracker_check(const void* file, size_t file_size, puppet_tracker_info* info) {
  tk::TrackerView view;
  tk::Problem problem;
  if (!tk::open_tracker(file, file_size, &view, &problem)) {
    if (info) tk::fill_refused_tracker_info(file, file_size, problem, info);
    return problem.status;
  }
  if (info) tk::fill_tracker_info(view, info);
  return PUPPET_OK;
}

puppet_status puppet_tracker_workspace_size(const void* file, size_t file_size, size_t* bytes) {
  if (!bytes) return PUPPET_ERROR_NULL_ARGUMENT;
  tk::TrackerView view;
  tk::Problem problem;
  if (!tk::open_tracker(file, file_size, &view, &problem)) return problem.status;
  *bytes = tk::plan_tracker_workspace(view).total;
  return PUPPET_OK;
}

puppet_status puppet_tracker_init(void* workspace, size_t workspace_size, const void* file,
                                  size_t file_size, puppet_tracker** out) {
  if (!workspace || !out) return PUPPET_ERROR_NULL_ARGUMENT;
  *out = nullptr;
  if ((reinterpret_cast<uintptr_t>(workspace) & 7u) != 0) return PUPPET_ERROR_MISALIGNED;
  tk::TrackerView view;
  tk::Problem problem;
  if (!tk::open_tracker(file, file_size, &view, &problem)) return problem.status;
  const tk::TrackerLayout layout = tk::plan_tracker_workspace(view);
  if (workspace_size < layout.total) return PUPPET_ERROR_WORKSPACE_TOO_SMALL;
  uint8_t* base = static_cast<uint8_t*>(workspace);
  // The record is plain data (integers, pointers, bools): zeroed bytes are a valid one.
  memset(base, 0, sizeof(puppet_tracker));
  puppet_tracker* t = reinterpret_cast<puppet_tracker*>(base + layout.tracker);
  t->file = view;
  t->layout = layout;
  tk::place_tracker_arrays(t, base);
  tk::reset_tracker(t);
  t->tag = kTrackerTag;
  *out = t;
  return PUPPET_OK;
}

puppet_status puppet_tracker_reset(puppet_tracker* pointer) {
  puppet_tracker* t = tk::tracker_from(pointer);
  if (!t) return PUPPET_ERROR_NULL_ARGUMENT;
  tk::reset_tracker(t);
  return PUPPET_OK;
}

puppet_status puppet_tracker_trace_get(const puppet_tracker* pointer, puppet_tracker_trace* trace) {
  const puppet_tracker* t = tk::tracker_from(pointer);
  if (!t || !trace) return PUPPET_ERROR_NULL_ARGUMENT;
  memset(trace, 0, sizeof *trace);
  trace->mask = t->mask;
  trace->depth_mm = t->depth[t->current];
  trace->person_pixels = t->found.pixels;
  trace->sampled_pixels = t->sampled;
  trace->stride = t->stride;
  trace->sample_pixel = t->sample_pixel;
  trace->sample_part = t->sample_part;
  for (uint32_t j = 0; j < PUPPET_USER_JOINTS; ++j) {
    trace->vote_joint_mm[j][0] = t->modes[j].position.x;
    trace->vote_joint_mm[j][1] = t->modes[j].position.y;
    trace->vote_joint_mm[j][2] = t->modes[j].position.z;
    trace->vote_confidence_q15[j] = t->modes[j].confidence_q15;
  }
  trace->person_found = t->found.found ? 1 : 0;
  trace->swapped = t->swapped ? 1 : 0;
  return PUPPET_OK;
}

}  // extern "C"
