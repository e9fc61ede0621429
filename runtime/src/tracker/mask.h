// The values of the tracker's mask (puppet_tracker_trace.mask), one byte per working pixel,
// and the bit the frame carries over from the last one while it is being made.
#pragma once

#include <stdint.h>

namespace puppet::rt::tracker {

constexpr uint8_t kMaskNone = 0;        // no reading, background or floor
constexpr uint8_t kMaskForeground = 1;  // foreground that is not the person
constexpr uint8_t kMaskPerson = 2;      // the person
// Between the foreground step and the person step only: the pixel was the person's in the
// last frame (the person step follows the person by it, the background leaves it alone).
constexpr uint8_t kMaskWasPerson = 4;

}  // namespace puppet::rt::tracker
