// The few vector operations the synthetic body's geometry shares (solids, volumes around a
// skeleton, posing, pose sampling), on the data model's Vec3.
#pragma once

#include "model/geometry.h"
#include "tracker/synthetic/portable_trig.h"

namespace puppet::trainer::tracker::synthetic {

// v scaled to length 1; `fallback` when v is (nearly) zero.
inline formats::Vec3 unit_or(const formats::Vec3& v, const formats::Vec3& fallback) {
  const double n = formats::norm(v);
  return n > 1e-9 ? v * (1.0 / n) : fallback;
}

// v less its component along the unit `axis`.
inline formats::Vec3 without(const formats::Vec3& v, const formats::Vec3& unit_axis) {
  return v - unit_axis * formats::dot(v, unit_axis);
}

// The unit vector perpendicular to the unit `axis` nearest `hint`, or nearest `second` when
// `hint` lies along the axis (`second` must not).
inline formats::Vec3 perpendicular(const formats::Vec3& axis, const formats::Vec3& hint,
                                   const formats::Vec3& second) {
  const formats::Vec3 p = without(hint, axis);
  if (formats::dot(p, p) > 1e-6 * formats::dot(hint, hint)) return unit_or(p, p);
  return unit_or(without(second, axis), second);
}

// v turned about the unit `axis` by the angle (Rodrigues' formula).
inline formats::Vec3 rotated(const formats::Vec3& v, const formats::Vec3& axis, SinCos a) {
  return v * a.cos + formats::cross(axis, v) * a.sin + axis * (formats::dot(axis, v) * (1 - a.cos));
}

}  // namespace puppet::trainer::tracker::synthetic
