// Four-quadrant arctangent of integer coordinates at any scale.
#pragma once

#include <stdint.h>

#include "fixed/types.h"

namespace puppet::rt {

// The angle of (x, y) in angle_q28_t, in (-pi, pi]: every result lies in
// [-kPiQ28 + 1, kPiQ28], the half turn itself (y = 0, x < 0) is +kPiQ28, and atan2(0, 0)
// is 0. Any int32 inputs, INT32_MIN included; only the ratio matters. Within 0.5 + 2^-19
// LSB of the true angle, 0.531 for the renamed -kPiQ28 + 1 (docs/runtime/fixed-point.md has
// the measured figures).
angle_q28_t atan2_q28(int32_t y, int32_t x);

// The angle of (x_negative ? -x_magnitude : x_magnitude, y_magnitude), y >= 0, in Q64
// turns within [0, 2^63] (up to half a turn), for callers that keep more precision than
// angle_q28_t. (0, 0) gives 0.
uint64_t atan2_upper_half_turns(uint64_t y_magnitude, uint64_t x_magnitude, bool x_negative);

}  // namespace puppet::rt
