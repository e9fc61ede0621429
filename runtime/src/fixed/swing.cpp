#include "fixed/swing.h"

#include "fixed/atan2.h"
#include "fixed/bits.h"
#include "fixed/rotvec.h"
#include "fixed/scale.h"
#include "fixed/vec3.h"
#include "fixed/wide.h"

namespace puppet::rt {

namespace {

// a1 b1 - a2 b2, exact (saturated only past int64, out of reach of unit inputs).
int64_t exact_difference(int32_t a1, int32_t b1, int32_t a2, int32_t b2) {
  WideSum sum;
  sum.add_product(a1, b1);
  sum.subtract_product(a2, b2);
  return sum.saturated64();
}

// from x e for the coordinate axis e on which from has its smallest component: a vector
// perpendicular to from, of length at least |from| * sqrt(2/3).
Vec3Q30 perpendicular_to(Vec3Q30 f) {
  const uint32_t ax = magnitude32(f.x), ay = magnitude32(f.y), az = magnitude32(f.z);
  if (ax <= ay && ax <= az) return {0, f.z, negate_saturated(f.y)};  // f x (1, 0, 0)
  if (ay <= az) return {negate_saturated(f.z), 0, f.x};              // f x (0, 1, 0)
  return {f.y, negate_saturated(f.x), 0};                            // f x (0, 0, 1)
}

uint64_t magnitude64(int64_t v) {
  const uint64_t u = static_cast<uint64_t>(v);
  return v < 0 ? 0u - u : u;
}

}  // namespace

Swing swing_rotvec(Vec3Q30 from, Vec3Q30 to) {
  constexpr uint64_t kHalfTurn = uint64_t{1} << 63;
  // The cross and dot products in Q60, exact: near the half turn the axis is carried by
  // a cross product only a few LSB long, so it must not be rounded to q30 first.
  const int64_t c[3] = {exact_difference(from.y, to.z, from.z, to.y),
                        exact_difference(from.z, to.x, from.x, to.z),
                        exact_difference(from.x, to.y, from.y, to.x)};
  WideSum dot_sum;
  dot_sum.add_product(from.x, to.x);
  dot_sum.add_product(from.y, to.y);
  dot_sum.add_product(from.z, to.z);
  const int64_t dot = dot_sum.saturated64();  // |from| |to| cos(angle)
  uint64_t largest = 0;
  for (int64_t v : c) largest = magnitude64(v) > largest ? magnitude64(v) : largest;
  if (largest == 0) {
    if (dot >= 0) return {{0, 0, 0}, dot > 0};  // the same direction, or an input is 0
    const Vec3Q30 p = perpendicular_to(from);
    const int32_t axis[3] = {p.x, p.y, p.z};
    return {scale_axis_by_angle(axis, norm3_rounded(p.x, p.y, p.z), kHalfTurn), false};
  }
  // The axis: c scaled to the full range (30 significant bits whatever its size).
  const int shift = full_range_shift(largest);
  int32_t axis[3];
  scale_components(c, 3, shift, axis);
  const uint32_t s = norm3_rounded(axis[0], axis[1], axis[2]);  // |c| / 2^shift
  // The angle from |c| and the dot at their true ratio. A small c (shift <= 0) means an
  // angle within 2^-29 rad of 0 or pi, where |c| rounded at its own scale is plenty.
  uint64_t sine = 0;
  uint64_t cosine = magnitude64(dot);
  if (shift <= 0) {
    sine = norm3_rounded(static_cast<int32_t>(c[0]), static_cast<int32_t>(c[1]),
                         static_cast<int32_t>(c[2]));
  } else if (shift <= 31) {
    sine = uint64_t{s} << shift;
  } else {  // only far beyond unit inputs
    sine = uint64_t{s} << 31;
    cosine >>= shift - 31;
  }
  const uint64_t angle = atan2_upper_half_turns(sine, cosine, dot < 0);
  return {scale_axis_by_angle(axis, s, angle), true};
}

QuatQ30 swing_quat(Vec3Q30 from, Vec3Q30 to) {
  return quat_from_rotvec(swing_rotvec(from, to).rotvec);
}

}  // namespace puppet::rt
