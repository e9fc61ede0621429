#include "fixed/reciprocal.h"

#include "fixed/bits.h"
#include "fixed/wide.h"

namespace puppet::rt {

namespace {

// The linear start 48/17 - 32/17 * x for 1/x on [1/2, 1), in u2.31 (relative error <= 1/17).
constexpr uint64_t kStartOffsetQ31 = 6063483241u;  // round(48/17 * 2^31)
constexpr uint64_t kStartSlopeQ31 = 4042322161u;   // round(32/17 * 2^31)
constexpr uint64_t kNumerator = (uint64_t{1} << 63) - 1;

struct QuotientRemainder {
  uint64_t quotient;
  uint64_t remainder;
  bool saturated;
};

// floor(num / den) and its remainder, for a quotient below 2^32 and den > 0, from
// multiplies only.
QuotientRemainder divide_by_multiplies(uint64_t num, uint32_t den) {
  const int shift = clz32(den);
  const uint32_t r = reciprocal_normalized(den << shift);  // r <= 2^(63+shift) / den
  // num * r / 2^(63-shift) <= num / den, so the estimate never overshoots; r is short of
  // the true reciprocal by less than 2^-31 relative, so it is at most 3 below.
  uint64_t quotient = shift_right_low64(multiply_wide(num, r), 63 - shift);
  uint64_t remainder = num - quotient * den;
  while (remainder >= den) {
    ++quotient;
    remainder -= den;
  }
  return {quotient, remainder, false};
}

// floor(num / den) and its remainder, or saturated when the quotient needs more than 32 bits.
QuotientRemainder divide_with_remainder(uint64_t num, uint32_t den) {
  if (den == 0 || (num >> 32) >= den) return {UINT32_MAX, 0, true};
#if PUPPET_RT_HARDWARE_DIVIDE_AND_CLZ
  const uint64_t quotient = num / den;  // one instruction here, exact like the other path
  return {quotient, num - quotient * den, false};
#else
  return divide_by_multiplies(num, den);
#endif
}

}  // namespace

uint32_t divide_floor_by_multiplies(uint64_t num, uint32_t den) {
  if (den == 0 || (num >> 32) >= den) return UINT32_MAX;
  return static_cast<uint32_t>(divide_by_multiplies(num, den).quotient);
}

uint32_t reciprocal_normalized(uint32_t m) {
  // y approximates 2^32 / m in u2.31; each Newton step y += y * (1 - m * y) squares the
  // relative error: 1/17, 2^-8.2, 2^-16.4, 2^-32.7.
  uint64_t y = kStartOffsetQ31 - ((kStartSlopeQ31 * m) >> 32);
  for (int step = 0; step < 3; ++step) {
    // m * y is x * y in Q63 (below 2^64: x * y <= 1 + 1/17); 1 - x * y in Q63 is signed.
    const int64_t error_q63 = as_signed64((uint64_t{1} << 63) - m * y);
    const int64_t correction =
        shift_right_floor(as_signed64(y) * shift_right_floor(error_q63, 31), 32);
    y = static_cast<uint64_t>(as_signed64(y) + correction);
  }
  // Rounding in the steps leaves y within a few LSB; step to the exact floor.
  uint64_t product = y * m;  // y * m is within a few m of 2^63
  while (product > kNumerator) {
    --y;
    product -= m;
  }
  while (kNumerator - product >= m) {
    ++y;
    product += m;
  }
  return static_cast<uint32_t>(y);
}

uint32_t divide_floor(uint64_t num, uint32_t den) {
  return static_cast<uint32_t>(divide_with_remainder(num, den).quotient);
}

uint32_t divide_rounded(uint64_t num, uint32_t den) {
  const QuotientRemainder q = divide_with_remainder(num, den);
  if (q.saturated) return UINT32_MAX;
  // num / den >= quotient + 1/2  <=>  2 * remainder >= den.
  if (2 * q.remainder >= den && q.quotient != UINT32_MAX)
    return static_cast<uint32_t>(q.quotient + 1);
  return static_cast<uint32_t>(q.quotient);
}

q16_16_t divide_q16_16(int32_t num, int32_t den) {
  const bool negative = (num < 0) != (den < 0);
  if (den == 0) return num == 0 ? 0 : num > 0 ? INT32_MAX : INT32_MIN;
  // |num| * 2^16 <= 2^47; a quotient past 32 bits saturates, and so does the int32 range.
  const uint64_t num_q16 = uint64_t{magnitude32(num)} << 16;
  return signed_saturated(divide_rounded(num_q16, magnitude32(den)), negative);
}

}  // namespace puppet::rt
