// The votes a frame's samples cast for one joint, as the forest leaves them and mean shift
// reads them. Each joint has room for `capacity` votes in the workspace; when more come, the
// list thins itself by a fixed rule (below), so the result never depends on anything but the
// votes in their order.
#pragma once

#include <stdint.h>

namespace puppet::rt::tracker {

struct Vote {
  int16_t x, y, z;    // camera space, mm (within int16: tracker_format.h's bounds)
  uint16_t reserved;  // 0 as the forest writes it; mean shift's copy marks its ball's votes
  uint32_t weight;    // the leaf's weight_q8 times the pixel's area, (z^2 + 2^13) >> 14
};
static_assert(sizeof(Vote) == 12, "a vote is 12 bytes in the workspace");

// Arrival k (counting from 0 this frame) is kept when k & keep_mask is 0. When the list is
// full and another vote is to be kept, every second kept vote is dropped (the list keeps
// indices 0, 2, 4, ...) and keep_mask gains a bit: the list is then exactly the arrivals that
// are multiples of keep_mask + 1, an even thinning of the samples' raster order.
struct VoteList {
  uint32_t count = 0;
  uint32_t seen = 0;
  uint32_t keep_mask = 0;
};

}  // namespace puppet::rt::tracker
