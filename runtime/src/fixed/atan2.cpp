#include "fixed/atan2.h"

#include "fixed/angle_units.h"
#include "fixed/bits.h"
#include "fixed/cordic.h"

namespace puppet::rt {

uint64_t atan2_upper_half_turns(uint64_t y_magnitude, uint64_t x_magnitude, bool x_negative) {
  constexpr uint64_t kHalfTurn = uint64_t{1} << 63;
  // The axes are answered exactly rather than to within the CORDIC residual.
  if (y_magnitude == 0) return x_negative && x_magnitude != 0 ? kHalfTurn : 0;
  if (x_magnitude == 0) return kHalfTurn / 2;
  const uint64_t first_quadrant = cordic_vector_angle(x_magnitude, y_magnitude);
  // Reflecting across the y axis in turns is exact (the half turn is 2^63), so the only
  // rounding is the final conversion to radians.
  return x_negative ? kHalfTurn - first_quadrant : first_quadrant;
}

angle_q28_t atan2_q28(int32_t y, int32_t x) {
  const uint64_t turns = atan2_upper_half_turns(magnitude32(y), magnitude32(x), x < 0);
  const int32_t magnitude = static_cast<int32_t>(turns_to_radians(turns, 28));  // <= kPiQ28
  if (y >= 0) return magnitude;
  // Just below the negative x axis the nearest angle_q28_t can be -kPiQ28 itself, which
  // would give the half turn a second name; -kPiQ28 + 1 is 0.53 LSB from -pi.
  return magnitude == kPiQ28 ? -(kPiQ28 - 1) : -magnitude;
}

}  // namespace puppet::rt
