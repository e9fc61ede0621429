#include "fixed/quat.h"

#include "fixed/bits.h"
#include "fixed/normalize.h"
#include "fixed/wide.h"

namespace puppet::rt {

QuatQ30 quat_multiply(QuatQ30 a, QuatQ30 b) {
  WideSum w, x, y, z;
  w.add_product(a.w, b.w);
  w.subtract_product(a.x, b.x);
  w.subtract_product(a.y, b.y);
  w.subtract_product(a.z, b.z);
  x.add_product(a.w, b.x);
  x.add_product(a.x, b.w);
  x.add_product(a.y, b.z);
  x.subtract_product(a.z, b.y);
  y.add_product(a.w, b.y);
  y.subtract_product(a.x, b.z);
  y.add_product(a.y, b.w);
  y.add_product(a.z, b.x);
  z.add_product(a.w, b.z);
  z.add_product(a.x, b.y);
  z.subtract_product(a.y, b.x);
  z.add_product(a.z, b.w);
  return {w.round_shift_saturated(30), x.round_shift_saturated(30), y.round_shift_saturated(30),
          z.round_shift_saturated(30)};
}

QuatQ30 quat_conjugate(QuatQ30 q) {
  return {q.w, negate_saturated(q.x), negate_saturated(q.y), negate_saturated(q.z)};
}

UnitQuat quat_normalize(QuatQ30 q) {
  const int32_t in[4] = {q.w, q.x, q.y, q.z};
  q30_t out[4] = {0, 0, 0, 0};
  if (!normalize_components(in, 4, out)) return {kQuatIdentity, false};
  return {{out[0], out[1], out[2], out[3]}, true};
}

QuatQ30 quat_nlerp(QuatQ30 a, QuatQ30 b, q30_t t) {
  const q30_t tb = t < 0 ? 0 : t > kQ30One ? kQ30One : t;
  const q30_t ta = kQ30One - tb;
  const int32_t ca[4] = {a.w, a.x, a.y, a.z};
  const int32_t cb[4] = {b.w, b.x, b.y, b.z};
  WideSum dot;
  for (int i = 0; i < 4; ++i) dot.add_product(ca[i], cb[i]);
  const bool flip = dot.negative();  // q and -q are one rotation: take the shorter arc
  int32_t blend[4];
  for (int i = 0; i < 4; ++i) {
    WideSum sum;
    sum.add_product(ta, ca[i]);
    if (flip) {
      sum.subtract_product(tb, cb[i]);
    } else {
      sum.add_product(tb, cb[i]);
    }
    // Any scale works for the normalisation; the rounding keeps 30 bits for unit inputs.
    blend[i] = sum.round_shift_saturated(30);
  }
  q30_t out[4] = {0, 0, 0, 0};
  if (!normalize_components(blend, 4, out)) return kQuatIdentity;
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace puppet::rt
