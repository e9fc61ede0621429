// The integer rules the tracker's steps share: a signed rounded division, the camera's
// probe scale and the surface point of a working pixel (tracker_format.h states both rules;
// this is their code, used by the forest, the floor and the trainer's check alike).
#pragma once

#include <stdint.h>

#include "fixed/bits.h"
#include "fixed/reciprocal.h"
#include "fixed/types.h"

namespace puppet::rt::tracker {

// num / den rounded to the nearest integer, halves away from zero, saturated to int32;
// den > 0. The runtime's one divider (fixed/reciprocal.h) on the magnitude.
inline int32_t divide_signed_rounded(int64_t num, uint32_t den) {
  const bool negative = num < 0;
  const uint64_t m = negative ? 0 - static_cast<uint64_t>(num) : static_cast<uint64_t>(num);
  return signed_saturated(divide_rounded(m, den), negative);
}

// The row of working pixel `index` (row * 320 + col, below 76800): index / 320 without a
// division (Cortex-M0 has no divide and no 32 x 32 -> 64 multiply to do it by a constant).
// floor(index / 64) * 13108 / 2^16 is floor(index / 320) for every index below 76800
// (checked over all of them by the tests).
inline uint32_t pixel_row(uint32_t index) {
  return ((index >> 6) * 13108u) >> 16;
}

struct Camera {
  int32_t focal_q16;  // working pixels * 2^16, 100 to 2000 px (the settings' check)
  int32_t center_x_q16, center_y_q16;
};

// The split rule's scale: (focal_q16 + z / 2) / z, pixels per millimetre at depth z in q16,
// for z in [400, 8000] mm (at most 327680).
inline int32_t probe_scale_q16(const Camera& c, uint32_t z_mm) {
  return static_cast<int32_t>(divide_floor(static_cast<uint32_t>(c.focal_q16) + (z_mm >> 1), z_mm));
}

// The camera-space point (mm) seen at working pixel (col, row) at depth z:
//   x = round((col * 2^16 - center_x_q16) * z / focal_q16)
//   y = round((center_y_q16 - row * 2^16) * z / focal_q16), halves away from zero.
inline Vec3Mm surface_point(const Camera& c, int32_t col, int32_t row, int32_t z_mm) {
  const uint32_t f = static_cast<uint32_t>(c.focal_q16);
  return {divide_signed_rounded(int64_t{col * 65536 - c.center_x_q16} * z_mm, f),
          divide_signed_rounded(int64_t{c.center_y_q16 - row * 65536} * z_mm, f), z_mm};
}

}  // namespace puppet::rt::tracker
