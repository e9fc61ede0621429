// Integer square roots, exact, by the binary digit-by-digit method: no multiply, no
// divide, one step per two bits of the argument (at most 16 or 32), the same bits on every
// target.
#pragma once

#include <stdint.h>

namespace puppet::rt {

// floor(sqrt(x)) for every uint32 x.
uint16_t isqrt32(uint32_t x);

// floor(sqrt(x)) for every uint64 x.
uint32_t isqrt64(uint64_t x);

// sqrt(x) rounded to the nearest integer (a tie cannot occur). Exact for every x up to
// (2^32 - 1/2)^2; above that the root rounds to 2^32, which saturates to 2^32 - 1.
uint32_t isqrt64_rounded(uint64_t x);

}  // namespace puppet::rt
