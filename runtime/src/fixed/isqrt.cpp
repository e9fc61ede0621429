#include "fixed/isqrt.h"

#include "fixed/bits.h"

namespace puppet::rt {

namespace {

// floor(sqrt(x)) for an unsigned T of 2 * kRootBits bits. Each step decides one bit of
// the root from the top: `root` holds the bits found so far, shifted so that
// trial = root + bit is (2 * found + new_bit) * new_bit in place, and the bit is 1 when
// the remainder still covers the trial. The remainder never exceeds 2 * root, so every
// value stays within T. The steps above x's top bit would each find a 0 (their trial is
// above x), so they start at `top_bit`, the highest set bit of x.
template <typename T>
T digit_by_digit_sqrt(T x, int top_bit) {
  T root = 0;
  T bit = T{1} << (top_bit & ~1);  // the highest power of 4 not above x
  while (bit != 0) {
    const T trial = root + bit;
    if (x >= trial) {
      x -= trial;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

}  // namespace

uint16_t isqrt32(uint32_t x) {
  if (x == 0) return 0;
  return static_cast<uint16_t>(digit_by_digit_sqrt<uint32_t>(x, 31 - clz32(x)));
}

uint32_t isqrt64(uint64_t x) {
  if (x == 0) return 0;
  return static_cast<uint32_t>(digit_by_digit_sqrt<uint64_t>(x, 63 - clz64(x)));
}

uint32_t isqrt64_rounded(uint64_t x) {
  const uint32_t root = isqrt64(x);
  const uint64_t remainder = x - uint64_t{root} * root;
  // sqrt(x) >= root + 1/2  <=>  x >= root^2 + root + 1/4  <=>  remainder > root.
  if (remainder > root && root != UINT32_MAX) return root + 1;
  return root;
}

}  // namespace puppet::rt
