// Exact 128-bit integer references for the fixed-point tests: the compiler's __int128
// where it has one (64-bit hosts and targets), Wide128 elsewhere (32-bit ARM).
#pragma once

#include <cstdint>

#include "wide128.h"

namespace puppet::test {

#if defined(__SIZEOF_INT128__)
__extension__ typedef __int128 int128;
__extension__ typedef unsigned __int128 uint128;
#else
using int128 = Wide128<true>;
using uint128 = Wide128<false>;
#endif

// floor(v / 2^n), shifting only non-negative values: the reference for the runtime's own
// shift_right_floor must not assume what it tests (how >> treats a negative value).
inline int128 floor_shift(int128 v, int n) {
  if (v < 0) return -((-v + (int128{1} << n) - 1) >> n);  // -ceil(|v| / 2^n)
  return v >> n;
}

// round(v / 2^n), halves up: the runtime's rounding.
inline int128 round_shift(int128 v, int n) {
  return floor_shift(v + (int128{1} << (n - 1)), n);
}

inline int64_t clamp_to_int32(int128 v) {
  return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : static_cast<int64_t>(v);
}

}  // namespace puppet::test
