#include "fixed/vec3.h"

#include "fixed/bits.h"
#include "fixed/isqrt.h"
#include "fixed/normalize.h"
#include "fixed/wide.h"

namespace puppet::rt {

namespace {

UnitVec3 normalize_triple(int32_t x, int32_t y, int32_t z) {
  const int32_t in[3] = {x, y, z};
  q30_t out[3] = {0, 0, 0};
  const bool valid = normalize_components(in, 3, out);
  return {{out[0], out[1], out[2]}, valid};
}

// a1 * b1 - a2 * b2 in q30 (one component of a cross product).
q30_t cross_term(int32_t a1, int32_t b1, int32_t a2, int32_t b2) {
  WideSum sum;
  sum.add_product(a1, b1);
  sum.subtract_product(a2, b2);
  return sum.round_shift_saturated(30);
}

}  // namespace

int64_t dot_mm(Vec3Mm a, Vec3Mm b) {
  WideSum sum;
  sum.add_product(a.x, b.x);
  sum.add_product(a.y, b.y);
  sum.add_product(a.z, b.z);
  return sum.saturated64();
}

q30_t dot_q30(Vec3Q30 a, Vec3Q30 b) {
  WideSum sum;
  sum.add_product(a.x, b.x);
  sum.add_product(a.y, b.y);
  sum.add_product(a.z, b.z);
  return sum.round_shift_saturated(30);
}

Vec3Q30 cross_q30(Vec3Q30 a, Vec3Q30 b) {
  return {cross_term(a.y, b.z, a.z, b.y), cross_term(a.z, b.x, a.x, b.z),
          cross_term(a.x, b.y, a.y, b.x)};
}

uint32_t norm3_rounded(int32_t x, int32_t y, int32_t z) {
  // Each square is at most 2^62, the sum at most 3 * 2^62 < 2^64; its root is below
  // 2^32 - 1/2, so the rounding never saturates.
  const uint64_t mx = magnitude32(x), my = magnitude32(y), mz = magnitude32(z);
  return isqrt64_rounded(mx * mx + my * my + mz * mz);
}

q30_t length_q30(Vec3Q30 v) {
  // The squares are Q60, so the root is Q30.
  const uint32_t length = norm3_rounded(v.x, v.y, v.z);
  return length > INT32_MAX ? INT32_MAX : static_cast<q30_t>(length);
}

UnitVec3 normalize_mm(Vec3Mm v) {
  return normalize_triple(v.x, v.y, v.z);
}
UnitVec3 normalize_q30(Vec3Q30 v) {
  return normalize_triple(v.x, v.y, v.z);
}

}  // namespace puppet::rt
