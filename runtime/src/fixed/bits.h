// Integer primitives whose results C++17 defines on every target. C++17 leaves the right
// shift of a negative number implementation-defined, makes the left shift of a negative
// number and signed overflow undefined, and leaves unsigned-to-signed conversion of large
// values implementation-defined. These helpers shift only non-negative values and convert
// only values that fit, so no result depends on the compiler (GCC and Clang turn each
// into the single instruction one would write by hand).
#pragma once

#include <stdint.h>

#include "fixed/target.h"

namespace puppet::rt {

// Count of leading zero bits; 32 for 0. Written out because __builtin_clz becomes a
// libgcc call (__clzsi2) on Cortex-M0; clz32 below uses the instruction where there is one.
constexpr int clz32_portable(uint32_t v) {
  if (v == 0) return 32;
  int n = 0;
  if (v < (1u << 16)) n += 16, v <<= 16;
  if (v < (1u << 24)) n += 8, v <<= 8;
  if (v < (1u << 28)) n += 4, v <<= 4;
  if (v < (1u << 30)) n += 2, v <<= 2;
  if (v < (1u << 31)) n += 1;
  return n;
}

constexpr int clz32(uint32_t v) {
#if PUPPET_RT_HARDWARE_DIVIDE_AND_CLZ
  return v == 0 ? 32 : __builtin_clz(v);
#else
  return clz32_portable(v);
#endif
}

constexpr int clz64(uint64_t v) {
  const uint32_t high = static_cast<uint32_t>(v >> 32);
  return high != 0 ? clz32(high) : 32 + clz32(static_cast<uint32_t>(v));
}

// floor(x / 2^n) for n in [0, 31] (an arithmetic shift). For x < 0, -1 - x is the
// non-negative ones' complement, and floor(x / 2^n) = -1 - floor((-1 - x) / 2^n).
constexpr int32_t shift_right_floor(int32_t x, int n) {
  return x >= 0 ? x >> n : -1 - ((-1 - x) >> n);
}

// floor(x / 2^n) for n in [0, 63].
constexpr int64_t shift_right_floor(int64_t x, int n) {
  return x >= 0 ? x >> n : -1 - ((-1 - x) >> n);
}

// round(x / 2^n), halves rounded up (toward +infinity), n in [1, 62]. Exact for every
// int64 x: the offset is added after the floor of the split parts, so nothing overflows.
constexpr int64_t shift_right_round(int64_t x, int n) {
  const int64_t floor_part = shift_right_floor(x, n);
  const int64_t remainder = x - floor_part * (int64_t{1} << n);  // in [0, 2^n)
  return floor_part + (remainder >= (int64_t{1} << (n - 1)) ? 1 : 0);
}

// The int32 nearest to x (saturation).
constexpr int32_t saturate32(int64_t x) {
  return x > INT32_MAX ? INT32_MAX : x < INT32_MIN ? INT32_MIN : static_cast<int32_t>(x);
}

// |x| as uint32: INT32_MIN gives 2^31. Unsigned negation is modular, hence defined.
constexpr uint32_t magnitude32(int32_t x) {
  return x < 0 ? 0u - static_cast<uint32_t>(x) : static_cast<uint32_t>(x);
}

// -x, saturated: -INT32_MIN gives INT32_MAX.
constexpr int32_t negate_saturated(int32_t x) {
  return x == INT32_MIN ? INT32_MAX : -x;
}

// The value `negative ? -m : m`, saturated to int32.
constexpr int32_t signed_saturated(uint64_t m, bool negative) {
  if (negative) return m >= (uint64_t{1} << 31) ? INT32_MIN : -static_cast<int32_t>(m);
  return m > INT32_MAX ? INT32_MAX : static_cast<int32_t>(m);
}

// The two's-complement reading of u (what a cast does on GCC and Clang, written so that
// C++17 defines it): values >= 2^63 map to u - 2^64.
constexpr int64_t as_signed64(uint64_t u) {
  return u <= static_cast<uint64_t>(INT64_MAX) ? static_cast<int64_t>(u)
                                               : -1 - static_cast<int64_t>(~u);
}

}  // namespace puppet::rt
