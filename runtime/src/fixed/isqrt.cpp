#include "fixed/isqrt.h"

namespace puppet::rt {

// Each step decides one bit of the root from the top: with `root` holding the bits found
// so far (shifted so that trial = root + bit is (2 * found + new_bit) * new_bit in place),
// the bit is 1 when the remainder still covers the trial. The remainder never exceeds
// 2 * root, so every value stays within the argument's width.
uint16_t isqrt32(uint32_t x) {
  uint32_t root = 0;
  uint32_t bit = uint32_t{1} << 30;
  for (int step = 0; step < 16; ++step) {
    const uint32_t trial = root + bit;
    if (x >= trial) {
      x -= trial;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint16_t>(root);
}

uint32_t isqrt64(uint64_t x) {
  uint64_t root = 0;
  uint64_t bit = uint64_t{1} << 62;
  for (int step = 0; step < 32; ++step) {
    const uint64_t trial = root + bit;
    if (x >= trial) {
      x -= trial;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint32_t>(root);
}

uint32_t isqrt64_rounded(uint64_t x) {
  const uint32_t root = isqrt64(x);
  const uint64_t remainder = x - uint64_t{root} * root;
  // sqrt(x) >= root + 1/2  <=>  x >= root^2 + root + 1/4  <=>  remainder > root.
  if (remainder > root && root != UINT32_MAX) return root + 1;
  return root;
}

}  // namespace puppet::rt
