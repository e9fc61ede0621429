// Double-precision quaternions for the job tests' references (the runtime-only build has no
// formats library, so the few operations the references need live here). (w, x, y, z),
// Hamilton, a * b applies b first, as the runtime's.
#pragma once

#include <algorithm>
#include <cmath>

#include "fixed/types.h"

namespace puppet::test {

struct DQuat {
  double w = 1, x = 0, y = 0, z = 0;
};

inline DQuat operator*(const DQuat& a, const DQuat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline double dot(const DQuat& a, const DQuat& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
inline DQuat scaled(const DQuat& q, double s) {
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}
inline DQuat conjugate(const DQuat& q) {
  return {q.w, -q.x, -q.y, -q.z};
}
inline DQuat normalized(const DQuat& q) {
  return scaled(q, 1 / std::sqrt(dot(q, q)));
}

inline DQuat from_q30(rt::QuatQ30 q) {
  constexpr double k = 1.0 / (1 << 30);
  return {q.w * k, q.x * k, q.y * k, q.z * k};
}
inline rt::QuatQ30 to_q30(const DQuat& q) {
  auto c = [](double v) { return static_cast<int32_t>(std::lround(v * (1 << 30))); };
  return {c(q.w), c(q.x), c(q.y), c(q.z)};
}

// exp of the rotation vector (radians).
inline DQuat exp_rotvec(double x, double y, double z) {
  const double angle = std::sqrt(x * x + y * y + z * z);
  if (angle == 0) return {};
  const double s = std::sin(angle / 2) / angle;
  return {std::cos(angle / 2), x * s, y * s, z * s};
}

// The angle of the rotation a^-1 b in radians, in [0, pi] (q and -q are one rotation).
// From the relative rotation's vector part and w by atan2: acos of the dot product would
// lose half the digits near 0 (its resolution there is 3e-8 rad).
inline double angle_between(const DQuat& a, const DQuat& b) {
  const DQuat r = conjugate(normalized(a)) * normalized(b);
  return 2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w));
}

// Normalised linear interpolation on the shorter arc, t in [0, 1].
inline DQuat nlerp(const DQuat& a, DQuat b, double t) {
  if (dot(a, b) < 0) b = scaled(b, -1);
  return normalized(
      {a.w + (b.w - a.w) * t, a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t});
}

// Spherical interpolation on the shorter arc, t in [0, 1].
inline DQuat slerp(DQuat a, DQuat b, double t) {
  a = normalized(a), b = normalized(b);
  if (dot(a, b) < 0) b = scaled(b, -1);
  const double c = std::min(1.0, dot(a, b));
  const double theta = std::acos(c);
  if (theta < 1e-9) return nlerp(a, b, t);
  const double sa = std::sin((1 - t) * theta) / std::sin(theta),
               sb = std::sin(t * theta) / std::sin(theta);
  return {a.w * sa + b.w * sb, a.x * sa + b.x * sb, a.y * sa + b.y * sb, a.z * sa + b.z * sb};
}

constexpr double kRadToDeg = 57.29577951308232;

}  // namespace puppet::test
