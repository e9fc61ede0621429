// A tracker: a validated file view and the state kept between frames, all inside the
// caller's workspace (tracker_layout.h). The C API hands out pointers to it as the opaque
// puppet_tracker; nothing outside the runtime sees this layout.
#pragma once

#include <stdint.h>

#include "tracker/cells.h"
#include "tracker/floor_plane.h"
#include "tracker/mean_shift_job.h"
#include "tracker/person_job.h"
#include "tracker/skeleton_job.h"
#include "tracker/tracker_layout.h"
#include "tracker/tracker_view.h"
#include "tracker/votes.h"

// "PUPT": set by init, so a pointer to anything else is refused.
constexpr uint32_t kTrackerTag = 0x54505550u;

struct puppet_tracker {
  uint32_t tag;
  puppet::rt::tracker::TrackerView file;
  puppet::rt::tracker::TrackerLayout layout;

  // Arrays in the workspace (tracker_layout.h).
  uint16_t* depth[2];
  uint16_t* background;
  uint8_t* age;
  uint8_t* mask;
  uint32_t* sample_pixel;
  uint8_t* sample_part;
  uint16_t* person_depth;
  uint16_t* raw_keys;
  uint16_t* cell_depth;
  uint8_t* cell_flags;
  uint16_t* cell_parent;
  uint16_t* cell_size;
  puppet::rt::tracker::Candidate* candidates;
  puppet::rt::tracker::Vote* votes;
  puppet::rt::tracker::Vote* nearby;
  puppet::rt::Vec3Mm* floor_points;

  // State (reset_tracker sets it).
  uint32_t frames;             // stepped since init or reset (wraps)
  uint32_t current;            // depth[current] is the last step's working image
  uint32_t background_frames;  // frames learned so far (up to the settings' count)
  puppet::rt::tracker::FloorPlane floor;
  puppet::rt::tracker::CellBox box;  // the foreground step's, for the person step
  puppet::rt::tracker::PersonState person;
  puppet::rt::tracker::SkeletonState skeleton;
  // The last step's results, for the trace.
  puppet::rt::tracker::PersonResult found;
  uint32_t sampled;
  uint16_t stride;
  bool swapped;
  puppet::rt::tracker::VoteList lists[puppet::rt::tracker::kJointCount];
  puppet::rt::tracker::JointMode modes[puppet::rt::tracker::kJointCount];
};

namespace puppet::rt::tracker {

// The tracker at `pointer`, or nullptr when it is none (NULL, or not made by init).
puppet_tracker* tracker_from(puppet_tracker* pointer);
const puppet_tracker* tracker_from(const puppet_tracker* pointer);

// Points the arrays into `workspace` (the record's file and layout are set).
void place_tracker_arrays(puppet_tracker* t, uint8_t* workspace);
// The state right after init: nothing learned, nobody followed.
void reset_tracker(puppet_tracker* t);

}  // namespace puppet::rt::tracker
