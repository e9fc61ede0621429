// Exact 128-bit integer references for the fixed-point tests (GCC and Clang provide
// __int128 on every desktop target the tests run on).
#pragma once

#include <cstdint>

namespace puppet::test {

__extension__ typedef __int128 int128;
__extension__ typedef unsigned __int128 uint128;

// floor(v / 2^n) without relying on the shift of a negative value.
inline int128 floor_shift(int128 v, int n) {
  const int128 d = int128{1} << n;
  int128 q = v / d;  // truncates toward zero
  if (q * d > v) --q;
  return q;
}

// round(v / 2^n), halves up: the runtime's rounding.
inline int128 round_shift(int128 v, int n) {
  return floor_shift(v + (int128{1} << (n - 1)), n);
}

inline int64_t clamp_to_int32(int128 v) {
  return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : static_cast<int64_t>(v);
}

}  // namespace puppet::test
