// Where a class's clip is in its playing: frames since the class began, kept as an exact
// integer so a clip played for an hour is where a clip played for a second would be. The
// time handed to ClipSampleJob is ticks / frame_rate seconds in Q16.16 (ticks count 2^16 per
// frame). A looping clip's clock wraps at the clip's span, a clamped one stops there.
#pragma once

#include <stdint.h>

#include "fixed/types.h"
#include "jobs/clip_sample_job.h"

namespace puppet::rt {

struct ClipClock {
  uint64_t ticks;  // frames * 2^16
};

// Seconds in Q16.16 at frame_rate frames per second.
q16_16_t clip_time(const ClipClock& clock, uint32_t frame_rate);

// One frame on, for a clip with this header (none: the clock just counts, saturating).
void advance_clock(ClipClock* clock, const ClipHeaderRecord* clip, uint32_t frame_rate);

}  // namespace puppet::rt
