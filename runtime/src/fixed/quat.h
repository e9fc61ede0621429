// Quaternion algebra in q30: (w, x, y, z), Hamilton, active; a * b applies b first.
#pragma once

#include "fixed/types.h"

namespace puppet::rt {

// a * b, each component correctly rounded (one rounding of the exact sum of four
// products) and saturated to int32.
QuatQ30 quat_multiply(QuatQ30 a, QuatQ30 b);

// (w, -x, -y, -z): the inverse of a unit quaternion. Exact (INT32_MIN saturates).
QuatQ30 quat_conjugate(QuatQ30 q);

struct UnitQuat {
  QuatQ30 q;   // the unit quaternion, or the identity for the zero quaternion
  bool valid;  // false for the zero quaternion
};

// q / |q| for q of any scale, each component within 1 LSB.
UnitQuat quat_normalize(QuatQ30 q);

// Normalised linear interpolation from a (t = 0) to b (t = 1) along the shorter arc (b is
// negated when a . b < 0); t in q30, clamped to [0, 1]. Unit result; the identity when
// the blend is the zero quaternion (a or b zero).
QuatQ30 quat_nlerp(QuatQ30 a, QuatQ30 b, q30_t t);

}  // namespace puppet::rt
