#include "fixed/sincos.h"

#include "fixed/angle_units.h"
#include "fixed/bits.h"
#include "fixed/cordic.h"

namespace puppet::rt {

namespace {

q30_t q60_to_unit_q30(int64_t v) {
  const int64_t rounded = shift_right_round(v, 30);
  // The kernel's few units of 2^-60 could carry a +-1.0 one LSB past it; a unit
  // component never exceeds 1, so clamping only removes error.
  return static_cast<q30_t>(rounded > kQ30One ? kQ30One : rounded < -kQ30One ? -kQ30One : rounded);
}

}  // namespace

SinCosQ30 sincos_turns(uint64_t turns) {
  // The nearest quarter turn k, and the rest within +-1/8 turn for the kernel.
  const uint64_t quarter = ((turns + (uint64_t{1} << 61)) >> 62) & 3u;
  const int64_t rest = as_signed64(turns - (quarter << 62));
  const CosSinQ60 cs = cordic_rotate(rest);
  const q30_t c = q60_to_unit_q30(cs.cos);
  const q30_t s = q60_to_unit_q30(cs.sin);
  // sin/cos of k * 90 deg + rest, by the quarter-turn identities (negation of values
  // within +-2^30 cannot overflow).
  switch (quarter) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

SinCosQ30 sincos_q28(angle_q28_t angle) {
  return sincos_turns(radians_to_turns(angle, 28));
}

}  // namespace puppet::rt
