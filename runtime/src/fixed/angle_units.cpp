#include "fixed/angle_units.h"

#include "fixed/bits.h"
#include "fixed/wide.h"

namespace puppet::rt {

namespace {

// From gen_constants.py (mpmath, 60 digits).
constexpr uint64_t kTurnsPerRadianQ63 = 2935890503282001226u;  // round(2^63 / pi)
constexpr uint64_t kPiQ61 = 7244019458077122842u;              // round(pi * 2^61)

}  // namespace

uint64_t radians_to_turns(int64_t angle, int frac_bits) {
  // turns * 2^64 = angle * 2^-frac_bits * 2^63 / pi. The product is below 2^95; its
  // quotient passes 2^64 for angles past a turn and wraps, which is the reduction.
  const uint64_t magnitude =
      angle < 0 ? 0u - static_cast<uint64_t>(angle) : static_cast<uint64_t>(angle);
  const uint64_t turns =
      shift_right_round_low64(multiply_wide(magnitude, kTurnsPerRadianQ63), frac_bits);
  return angle < 0 ? 0u - turns : turns;
}

uint64_t turns_to_radians(uint64_t turns, int frac_bits) {
  // radians * 2^f = turns * 2^-64 * 2 pi * 2^f = turns * (pi * 2^61) / 2^(124 - f).
  return shift_right_round_low64(multiply_wide(turns, kPiQ61), 124 - frac_bits);
}

}  // namespace puppet::rt
