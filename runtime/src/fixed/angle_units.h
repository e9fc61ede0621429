// Conversions between radians (fixed point) and Q64 turns (a full turn is 2^64), the unit
// the CORDIC kernels work in. Both directions use a 62-bit constant and a 128-bit product,
// so the conversion adds less than 2^-30 of an output LSB.
#pragma once

#include <stdint.h>

namespace puppet::rt {

// `angle` radians * 2^-frac_bits, frac_bits in [1, 32], |angle| <= 2^33, as Q64 turns
// modulo one turn (the reduction of any angle to the circle, exact to 2^-61 turns).
uint64_t radians_to_turns(int64_t angle, int frac_bits);

// `turns` (Q64, at most 2^63: half a turn) in radians * 2^frac_bits, rounded to nearest,
// frac_bits in [0, 60].
uint64_t turns_to_radians(uint64_t turns, int frac_bits);

}  // namespace puppet::rt
