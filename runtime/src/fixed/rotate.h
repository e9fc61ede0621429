// Rotating vectors by a unit quaternion, through its rotation matrix (computed once when
// many vectors share one rotation, as the bones of one joint do).
#pragma once

#include "fixed/types.h"

namespace puppet::rt {

// The matrix of the active rotation v -> q v q* of a unit quaternion q; each entry is one
// rounding of the exact expression (e.g. 1 - 2(y^2 + z^2)), saturated. q is not
// renormalised: one from quat_normalize (1 LSB per component) gives entries within 8.5 LSB
// of its rotation's, and rotated unit vectors within 9.4 LSB.
Mat3Q30 quat_to_matrix(QuatQ30 q);

// m v, each component one rounding of the exact sum, saturated to int32. The vector keeps
// its unit (mm in, mm out; q30 in, q30 out).
Vec3Mm rotate_mm(const Mat3Q30& m, Vec3Mm v);
Vec3Q30 rotate_q30(const Mat3Q30& m, Vec3Q30 v);

inline Vec3Mm quat_rotate_mm(QuatQ30 q, Vec3Mm v) {
  return rotate_mm(quat_to_matrix(q), v);
}
inline Vec3Q30 quat_rotate_q30(QuatQ30 q, Vec3Q30 v) {
  return rotate_q30(quat_to_matrix(q), v);
}

}  // namespace puppet::rt
