// Exact power-of-two scaling of a vector's components to the full int32 range. Functions
// that only care about a vector's direction (normalise, the log map, the swing) scale
// first, so a vector given at a small scale keeps 30 significant bits in its rounded
// length.
#pragma once

#include <stdint.h>

#include "fixed/bits.h"

namespace puppet::rt {

// The k for which largest / 2^k lies in [2^30, 2^31), for largest > 0 (k < 0 scales up).
constexpr int full_range_shift(uint64_t largest) {
  return 33 - clz64(largest);
}

// out = in / 2^shift for n <= 4 components whose largest magnitude is below 2^(31 + shift).
// Exact for shift <= 0; for shift > 0 the magnitudes are rounded (halves up; a positive
// 2^31 becomes 2^31 - 1), a change of at most 2^-31 of the largest.
void scale_components(const int64_t* in, int n, int shift, int32_t* out);

// out = in * 2^k, exactly, with k >= 0 the largest shift that keeps every component
// within int32: the largest magnitude ends in [2^30, 2^31] (a vector already reaching
// 2^30, INT32_MIN included, is left as it is). Returns false, writing zeros, for the zero
// vector.
bool scale_up_to_full_range(const int32_t* in, int n, int32_t* out);

}  // namespace puppet::rt
