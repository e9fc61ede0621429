// Reciprocal and division without a divide instruction. Cortex-M0 has none: `/` on 64
// bits becomes __aeabi_uldivmod, a long data-dependent loop in libgcc. These use Newton's
// iteration (multiplies only) and then one exact integer correction, so every result is
// the exact floor or the correctly rounded quotient, identical on every target. Where the
// target divides 64 bits in one instruction (fixed/target.h) the quotients come from it,
// the same bits. The runtime writes no other integer division.
#pragma once

#include <stdint.h>

#include "fixed/types.h"

namespace puppet::rt {

// floor((2^63 - 1) / m) for a normalised m in [2^31, 2^32): 2^32 / m in u1.31, within 1 LSB
// of 2^63 / m (exact floor of it except at m = 2^31, where 2^32 does not fit 32 bits).
uint32_t reciprocal_normalized(uint32_t m);

// floor(num / den), saturated to UINT32_MAX when the quotient needs more than 32 bits or
// den is 0.
uint32_t divide_floor(uint64_t num, uint32_t den);

// divide_floor by Newton's reciprocal and a correction, whatever the target: the path of
// targets without a divide instruction, for the tests to check on any host.
uint32_t divide_floor_by_multiplies(uint64_t num, uint32_t den);

// num / den rounded to the nearest integer (halves up), saturated like divide_floor.
uint32_t divide_rounded(uint64_t num, uint32_t den);

// num / den in Q16.16, rounded to nearest (halves away from zero), saturated to int32.
// den = 0 gives INT32_MAX or INT32_MIN by the sign of num, and 0 for 0 / 0.
q16_16_t divide_q16_16(int32_t num, int32_t den);

}  // namespace puppet::rt
