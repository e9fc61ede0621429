// Positions (mm) as the jobs that read, sample and blend them share them: the range check
// that keeps differences within int32, and linear interpolation. Internal.
#pragma once

#include <stdint.h>

#include "fixed/bits.h"
#include "fixed/types.h"

namespace puppet::rt {

// Every coordinate within +-limit mm.
inline bool within_mm(Vec3Mm p, uint32_t limit) {
  return magnitude32(p.x) <= limit && magnitude32(p.y) <= limit && magnitude32(p.z) <= limit;
}

// a + (b - a) t, rounded, for t in q30 within [0, 1]: the result lies between a and b.
inline mm_t lerp_mm(mm_t a, mm_t b, q30_t t) {
  return static_cast<mm_t>(a + shift_right_round((int64_t{b} - a) * t, 30));
}

inline Vec3Mm lerp_mm(Vec3Mm a, Vec3Mm b, q30_t t) {
  return {lerp_mm(a.x, b.x, t), lerp_mm(a.y, b.y, t), lerp_mm(a.z, b.z, t)};
}

}  // namespace puppet::rt
