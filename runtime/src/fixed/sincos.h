// Sine and cosine of any angle_q28_t (the whole int32 range, +-8 rad), in q30.
#pragma once

#include <stdint.h>

#include "fixed/types.h"

namespace puppet::rt {

struct SinCosQ30 {
  q30_t sin;
  q30_t cos;
};

// sin and cos of `angle`, each within 0.5 + 2^-17 LSB of the true value and within [-2^30, 2^30]
// (docs/runtime/fixed-point.md has the measured figure). The argument is reduced exactly:
// the angle goes to Q64 turns through a 128-bit product, where a turn wraps for free.
SinCosQ30 sincos_q28(angle_q28_t angle);

inline q30_t sin_q28(angle_q28_t angle) {
  return sincos_q28(angle).sin;
}
inline q30_t cos_q28(angle_q28_t angle) {
  return sincos_q28(angle).cos;
}

// sin and cos of an angle given in Q64 turns (any uint64: the whole circle).
SinCosQ30 sincos_turns(uint64_t turns);

}  // namespace puppet::rt
