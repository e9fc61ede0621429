// Arithmetic wider than 64 bits, from 64-bit pieces: exact sums of int32 products (a dot
// product of four INT32_MIN pairs is 2^64, past int64) and the 128-bit products behind the
// unit conversions (radians <-> turns, x / ln 2). 32 x 32 -> 64-bit multiplies only, which
// Cortex-M0 gets from __aeabi_lmul.
#pragma once

#include <stdint.h>

#include "fixed/bits.h"

namespace puppet::rt {

// An exact sum of up to four int64 terms (each |term| <= 2^62, e.g. int32 products), held
// as hi * 2^32 + lo with lo >= 0: hi collects the floors of the terms / 2^32, lo their
// low halves, so neither can overflow.
struct WideSum {
  int64_t hi = 0;
  uint64_t lo = 0;

  constexpr void add(int64_t term) {
    const int64_t term_hi = shift_right_floor(term, 32);
    hi += term_hi;
    lo += static_cast<uint64_t>(term - term_hi * (int64_t{1} << 32));  // in [0, 2^32)
  }
  constexpr void add_product(int32_t a, int32_t b) { add(int64_t{a} * b); }
  // |a * b| <= 2^62, so its negation fits in int64.
  constexpr void subtract_product(int32_t a, int32_t b) { add(-(int64_t{a} * b)); }

  // True when the sum is below zero.
  constexpr bool negative() const { return hi + static_cast<int64_t>(lo >> 32) < 0; }

  // round(sum / 2^n), halves up, saturated to int32, for n in [2, 32].
  constexpr int32_t round_shift_saturated(int n) const {
    // sum + 2^(n-1) = hi * 2^32 + (lo + 2^(n-1)), and 2^n divides hi * 2^32, so the floor
    // splits exactly. Four terms give |hi| <= 2^32, so hi * 2^(32-n) stays within 2^62.
    const uint64_t low_part = (lo + (uint64_t{1} << (n - 1))) >> n;
    return saturate32(hi * (int64_t{1} << (32 - n)) + static_cast<int64_t>(low_part));
  }

  // The sum, saturated to int64.
  constexpr int64_t saturated64() const {
    const int64_t top = hi + static_cast<int64_t>(lo >> 32);  // sum = top * 2^32 + low
    const int64_t low = static_cast<int64_t>(lo & 0xFFFFFFFFu);
    if (top > INT32_MAX) return INT64_MAX;
    if (top < INT32_MIN) return INT64_MIN;
    return top * (int64_t{1} << 32) + low;
  }
};

struct U128 {
  uint64_t hi;
  uint64_t lo;
};

// The exact product a * b from four 32 x 32 -> 64-bit multiplies: what a 32-bit target
// has. multiply_wide below uses it where the compiler has no 128-bit integer.
constexpr U128 multiply_wide_by_halves(uint64_t a, uint64_t b) {
  const uint64_t a_lo = a & 0xFFFFFFFFu, a_hi = a >> 32;
  const uint64_t b_lo = b & 0xFFFFFFFFu, b_hi = b >> 32;
  const uint64_t ll = a_lo * b_lo, lh = a_lo * b_hi, hl = a_hi * b_lo, hh = a_hi * b_hi;
  // The middle column: at most 3 * (2^32 - 1), no overflow.
  const uint64_t middle = (ll >> 32) + (lh & 0xFFFFFFFFu) + (hl & 0xFFFFFFFFu);
  return {hh + (lh >> 32) + (hl >> 32) + (middle >> 32), (middle << 32) | (ll & 0xFFFFFFFFu)};
}

// The exact product a * b. A 64-bit target's compiler has unsigned __int128, and one
// widening multiply instead of four (the RBF kernel's exp takes eight per support vector);
// both give the same bits (test_bits checks the halves against __int128).
constexpr U128 multiply_wide(uint64_t a, uint64_t b) {
#if defined(__SIZEOF_INT128__)
  __extension__ typedef unsigned __int128 Unsigned128;  // GCC and Clang, not ISO C++
  const Unsigned128 product = static_cast<Unsigned128>(a) * b;
  return {static_cast<uint64_t>(product >> 64), static_cast<uint64_t>(product)};
#else
  return multiply_wide_by_halves(a, b);
#endif
}

// The low 64 bits of floor(v / 2^n), n in [0, 127].
constexpr uint64_t shift_right_low64(U128 v, int n) {
  if (n == 0) return v.lo;
  if (n < 64) return (v.lo >> n) | (v.hi << (64 - n));
  return v.hi >> (n - 64);
}

// The low 64 bits of round(v / 2^n), halves up, n in [1, 127]: the floor plus the bit
// just below the cut, so no carry can run past 2^128. Callers either prove that the
// quotient fits 64 bits or want it modulo 2^64 (a phase in turns).
constexpr uint64_t shift_right_round_low64(U128 v, int n) {
  const uint64_t half_bit = n <= 64 ? (v.lo >> (n - 1)) & 1u : (v.hi >> (n - 65)) & 1u;
  return shift_right_low64(v, n) + half_bit;
}

}  // namespace puppet::rt
