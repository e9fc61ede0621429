// 3-vectors: positions in millimetres (Vec3Mm) and unit or general directions in q30
// (Vec3Q30). Every sum of products is exact (wide.h) and rounded once.
#pragma once

#include <stdint.h>

#include "fixed/types.h"

namespace puppet::rt {

// a . b in mm^2, exact; saturated to int64 (reachable only with components near 2^31).
int64_t dot_mm(Vec3Mm a, Vec3Mm b);

// a . b in q30, correctly rounded (halves up), saturated to int32.
q30_t dot_q30(Vec3Q30 a, Vec3Q30 b);

// a x b in q30, each component correctly rounded and saturated.
Vec3Q30 cross_q30(Vec3Q30 a, Vec3Q30 b);

// |(x, y, z)| rounded to the nearest integer, exact for every int32 triple (at most
// sqrt(3) * 2^31 < 2^32).
uint32_t norm3_rounded(int32_t x, int32_t y, int32_t z);

// |v| in mm, correctly rounded.
inline uint32_t length_mm(Vec3Mm v) {
  return norm3_rounded(v.x, v.y, v.z);
}

// |v| in q30, correctly rounded, saturated to INT32_MAX (just below 2.0).
q30_t length_q30(Vec3Q30 v);

struct UnitVec3 {
  Vec3Q30 v;   // the unit vector, or (0, 0, 0) for the zero vector
  bool valid;  // false for the zero vector, which has no direction
};

// v / |v| in q30 for v of any scale (mm or q30), each component within 1 LSB.
UnitVec3 normalize_mm(Vec3Mm v);
UnitVec3 normalize_q30(Vec3Q30 v);

}  // namespace puppet::rt
