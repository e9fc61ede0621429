#include "fixed/rotvec.h"

#include "fixed/angle_units.h"
#include "fixed/atan2.h"
#include "fixed/bits.h"
#include "fixed/reciprocal.h"
#include "fixed/scale.h"
#include "fixed/sincos.h"
#include "fixed/vec3.h"
#include "fixed/wide.h"

namespace puppet::rt {

namespace {

// round(s * a / 2^30), a unit component times a sine.
q30_t scale_q30(q30_t s, q30_t a) {
  WideSum sum;
  sum.add_product(s, a);
  return sum.round_shift_saturated(30);
}

}  // namespace

QuatQ30 quat_from_axis_angle(Vec3Q30 unit_axis, angle_q28_t angle) {
  const SinCosQ30 half = sincos_turns(radians_to_turns(angle, 29));
  return {half.cos, scale_q30(half.sin, unit_axis.x), scale_q30(half.sin, unit_axis.y),
          scale_q30(half.sin, unit_axis.z)};
}

QuatQ30 quat_from_rotvec(RotVecQ28 r) {
  // |r| in Q28 is the half angle in Q29 (up to sqrt(3) * 8 rad, below 2^32).
  const uint32_t angle = norm3_rounded(r.x, r.y, r.z);
  if (angle == 0) return kQuatIdentity;  // only r = 0 itself
  const SinCosQ30 half = sincos_turns(radians_to_turns(angle, 29));
  // Vector part sin(|r|/2) * r_i / |r|: |r_i| <= angle, so the quotient is at most
  // |sin| <= 2^30. For tiny r, sin(|r|/2) in q30 is 2 |r| in Q28 and the ratio is
  // exactly r_i / 2: no 0/0 and no loss near zero.
  const uint64_t sine = magnitude32(half.sin);
  const int32_t c[3] = {r.x, r.y, r.z};
  q30_t v[3];
  for (int i = 0; i < 3; ++i) {
    const uint32_t m = divide_rounded(sine * magnitude32(c[i]), angle);
    v[i] = signed_saturated(m, (c[i] < 0) != (half.sin < 0));
  }
  return {half.cos, v[0], v[1], v[2]};
}

RotVecQ28 scale_axis_by_angle(const int32_t c[3], uint32_t s, uint64_t angle_turns) {
  // angle in Q30 radians (at most pi * 2^30 < 2^32); angle * |c_i| < 2^63.
  if (s == 0) return {0, 0, 0};
  const uint64_t angle = turns_to_radians(angle_turns, 30);
  angle_q28_t out[3];
  for (int i = 0; i < 3; ++i) {
    // |c_i| <= s, so the quotient is at most angle; (floor(N / s) + 2) / 4 rounds
    // N / (4 s), Q30 to Q28, with one rounding.
    const uint64_t q30 = divide_floor(angle * magnitude32(c[i]), s);
    out[i] = signed_saturated((q30 + 2) >> 2, c[i] < 0);
  }
  return {out[0], out[1], out[2]};
}

RotVecQ28 quat_to_rotvec(QuatQ30 q) {
  // Only the direction of q enters, so a small q is scaled up (exactly) first: its
  // largest component then reaches 2^30. -q is q's rotation: with w < 0 the vector is read from
  // (|w|, -v), so the angle 2 atan2(|v|, |w|) is at most pi.
  const int32_t in[4] = {q.w, q.x, q.y, q.z};
  int32_t c[4];
  if (!scale_up_to_full_range(in, 4, c)) return {0, 0, 0};
  const uint32_t s = norm3_rounded(c[1], c[2], c[3]);
  if (s == 0) return {0, 0, 0};
  // Near the identity |v| is small and its rounding matters, but the angle is then
  // 2 |v| / w to first order, so the rounding cancels in angle * v / |v|.
  const uint64_t half_angle = atan2_upper_half_turns(s, magnitude32(c[0]), false);
  const RotVecQ28 r = scale_axis_by_angle(c + 1, s, 2 * half_angle);
  if (q.w >= 0) return r;
  return {negate_saturated(r.x), negate_saturated(r.y), negate_saturated(r.z)};
}

}  // namespace puppet::rt
