// Where each piece of a tracker lies in the caller's workspace. The file decides two sizes
// (sample_pixels, vote_capacity); the rest is the working image's. Every array starts on an
// 8-byte boundary; plan_tracker_workspace gives the offsets and the total that
// puppet_tracker_workspace_size reports.
//
// Kept between frames: the working image of this frame and the last (the background's
// stability test reads both; the trace shows this one), the background and its adoption
// ages, the mask, the samples and their parts (the trace shows them until the next step),
// and the person's depth image for the forest (far outside the person: the person step
// rewrites only the cells it visits). The frame's scratch: one region that the depth input
// uses first (its keys of RAW11 values), the foreground and person steps' cells then (with
// the floor fit's points, at the end of learning), and the forest's votes last (with the
// copy mean shift makes of those near a point).
#pragma once

#include <stdint.h>

#include "tracker/tracker_view.h"

namespace puppet::rt::tracker {

struct TrackerLayout {
  uint32_t tracker = 0;  // the puppet_tracker record
  // Kept between frames.
  uint32_t depth[2] = {0, 0};  // uint16[320 * 240] each
  uint32_t background = 0;     // uint16[320 * 240]
  uint32_t age = 0;            // uint8[320 * 240]
  uint32_t mask = 0;           // uint8[320 * 240]
  uint32_t sample_pixel = 0;   // uint32[sample_pixels]
  uint32_t sample_part = 0;    // uint8[sample_pixels]
  uint32_t person_depth = 0;   // uint16[320 * 240]
  // The frame's scratch.
  uint32_t shared = 0;        // the region below, in turn:
  uint32_t raw_keys = 0;      //   the depth input: uint16[kRawValues + 1]
  uint32_t cell_depth = 0;    //   the foreground and person steps: uint16[kCells]
  uint32_t cell_flags = 0;    //     uint8[kCells]
  uint32_t cell_parent = 0;   //     uint16[kCells]
  uint32_t cell_size = 0;     //     uint16[kCells]
  uint32_t candidates = 0;    //     Candidate[kMaxCandidates]
  uint32_t floor_points = 0;  //     the floor fit: Vec3Mm[kFloorPoints]
  uint32_t votes = 0;         //   the forest and mean shift: Vote[20 * vote_capacity]
  uint32_t nearby = 0;        //     mean shift's votes near a point: Vote[2 * vote_capacity]
  uint32_t total = 0;
};

TrackerLayout plan_tracker_workspace(const TrackerView& file);

}  // namespace puppet::rt::tracker
