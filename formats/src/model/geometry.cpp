#include "model/geometry.h"

#include <algorithm>

namespace puppet::formats {

Quat normalized(const Quat& q) {
  double n = std::sqrt(dot(q, q));
  if (!(n > 0) || !std::isfinite(n)) return {};
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

Vec3 rotate(const Quat& q, const Vec3& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), with u the vector part.
  Vec3 u{q.x, q.y, q.z};
  Vec3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}

Quat axis_angle(const Vec3& unit_axis, double angle) {
  double s = std::sin(angle / 2);
  return {std::cos(angle / 2), unit_axis.x * s, unit_axis.y * s, unit_axis.z * s};
}

Quat slerp(Quat a, Quat b, double t) {
  double d = dot(a, b);
  if (d < 0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    d = -d;
  }
  if (d > 0.9995) {  // nearly parallel: linear interpolation is exact to rounding
    return normalized({a.w + (b.w - a.w) * t, a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t,
                       a.z + (b.z - a.z) * t});
  }
  double theta = std::acos(std::min(1.0, d));
  double s = std::sin(theta);
  double wa = std::sin((1 - t) * theta) / s;
  double wb = std::sin(t * theta) / s;
  return {a.w * wa + b.w * wb, a.x * wa + b.x * wb, a.y * wa + b.y * wb, a.z * wa + b.z * wb};
}

double angle_between(const Quat& a, const Quat& b) {
  double d = std::fabs(dot(normalized(a), normalized(b)));
  return 2 * std::acos(std::min(1.0, d));
}

Mat3 to_matrix(const Quat& q) {
  double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

Quat from_matrix(const Mat3& m) {
  // Shepperd's method: pick the largest of w, x, y, z to divide by.
  double trace = m[0][0] + m[1][1] + m[2][2];
  Quat q;
  if (trace > 0) {
    double s = std::sqrt(trace + 1.0) * 2;
    q = {0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    double s = std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2;
    q = {(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] > m[2][2]) {
    double s = std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2;
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s};
  } else {
    double s = std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2;
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s};
  }
  return normalized(q);
}

static Vec3 unit_axis(int axis) {
  Vec3 v;
  v[axis] = 1;
  return v;
}

Quat from_euler_degrees(const AxisOrder& order, const std::array<double, 3>& deg) {
  Quat q;
  for (int i = 0; i < 3; ++i) q = q * axis_angle(unit_axis(order[i]), radians(deg[i]));
  return q;
}

std::array<double, 3> to_euler_degrees(const AxisOrder& order, const Quat& q) {
  // R = Ra(alpha) Rb(beta) Rc(gamma) with (i, j, k) = order; s = +1 for an even (cyclic)
  // permutation of (x, y, z), -1 for an odd one.
  Mat3 m = to_matrix(normalized(q));
  int i = order[0], j = order[1], k = order[2];
  double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  double sin_beta = std::clamp(s * m[i][k], -1.0, 1.0);
  double alpha, beta = std::asin(sin_beta), gamma;
  if (std::fabs(sin_beta) < 1 - 1e-12) {
    alpha = std::atan2(-s * m[j][k], m[k][k]);
    gamma = std::atan2(-s * m[i][j], m[i][i]);
  } else {  // gimbal lock: only alpha +- gamma is defined; put it all in alpha
    gamma = 0;
    alpha = std::atan2(s * m[k][j], m[j][j]);
  }
  return {degrees(alpha), degrees(beta), degrees(gamma)};
}

}  // namespace puppet::formats
