#include "fixed/rotate.h"

#include "fixed/wide.h"

namespace puppet::rt {

namespace {

// 2 (a1 b1 + sign * a2 b2) in q30: the Q60 products shifted by 29 rather than 30.
q30_t twice_sum(int32_t a1, int32_t b1, int32_t a2, int32_t b2, bool subtract) {
  WideSum sum;
  sum.add_product(a1, b1);
  if (subtract) {
    sum.subtract_product(a2, b2);
  } else {
    sum.add_product(a2, b2);
  }
  return sum.round_shift_saturated(29);
}

// 1 - 2 (a^2 + b^2) in q30: (2^59 - a^2 - b^2) / 2^29.
q30_t one_minus_twice_squares(int32_t a, int32_t b) {
  WideSum sum;
  sum.add(int64_t{1} << 59);
  sum.subtract_product(a, a);
  sum.subtract_product(b, b);
  return sum.round_shift_saturated(29);
}

void apply(const Mat3Q30& m, const int32_t in[3], int32_t out[3]) {
  for (int row = 0; row < 3; ++row) {
    WideSum sum;
    for (int col = 0; col < 3; ++col) sum.add_product(m.m[row][col], in[col]);
    out[row] = sum.round_shift_saturated(30);
  }
}

}  // namespace

Mat3Q30 quat_to_matrix(QuatQ30 q) {
  Mat3Q30 m{};
  m.m[0][0] = one_minus_twice_squares(q.y, q.z);
  m.m[0][1] = twice_sum(q.x, q.y, q.w, q.z, true);
  m.m[0][2] = twice_sum(q.x, q.z, q.w, q.y, false);
  m.m[1][0] = twice_sum(q.x, q.y, q.w, q.z, false);
  m.m[1][1] = one_minus_twice_squares(q.x, q.z);
  m.m[1][2] = twice_sum(q.y, q.z, q.w, q.x, true);
  m.m[2][0] = twice_sum(q.x, q.z, q.w, q.y, true);
  m.m[2][1] = twice_sum(q.y, q.z, q.w, q.x, false);
  m.m[2][2] = one_minus_twice_squares(q.x, q.y);
  return m;
}

Vec3Mm rotate_mm(const Mat3Q30& m, Vec3Mm v) {
  const int32_t in[3] = {v.x, v.y, v.z};
  int32_t out[3];
  apply(m, in, out);
  return {out[0], out[1], out[2]};
}

Vec3Q30 rotate_q30(const Mat3Q30& m, Vec3Q30 v) {
  const int32_t in[3] = {v.x, v.y, v.z};
  int32_t out[3];
  apply(m, in, out);
  return {out[0], out[1], out[2]};
}

}  // namespace puppet::rt
