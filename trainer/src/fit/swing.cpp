#include "fit/swing.h"

#include <cmath>

#include <Eigen/Geometry>

#include "model/geometry.h"

namespace puppet::trainer {

SwingBasis swing_basis(const Eigen::Vector3d& r) {
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(r[i]) < std::abs(r[k])) k = i;
  }
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
  // |r_k| <= 1/sqrt(3) for the least aligned axis, so the remainder has length >= 0.816.
  const Eigen::Vector3d a = (e - e.dot(r) * r).normalized();
  return {r, a, r.cross(a)};
}

Eigen::Vector3d swing_vector(const Eigen::Vector3d& r, const Eigen::Vector3d& d,
                             const Eigen::Vector3d& a) {
  const Eigen::Vector3d k = r.cross(d);
  const double s = k.norm();
  const double c = r.dot(d);
  if (s < 1e-12) {
    // Parallel (no swing) or antiparallel (half a turn, about the basis' first axis).
    return c > 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(formats::kPi * a);
  }
  // theta / sin(theta) with sin(theta) = s: atan2 keeps the ratio accurate (-> 1) as s -> 0.
  return k * (std::atan2(s, c) / s);
}

Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& v) {
  const double theta = v.norm();
  Eigen::Matrix3d cross;
  cross << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  // sin(theta)/theta and (1 - cos(theta))/theta^2, by their series below 1e-4 rad where the
  // quotients lose digits (the series' next terms are below 1e-17 there).
  double s, c;
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    s = 1 - t2 / 6;
    c = 0.5 - t2 / 24;
  } else {
    s = std::sin(theta) / theta;
    c = (1 - std::cos(theta)) / (theta * theta);
  }
  return Eigen::Matrix3d::Identity() + s * cross + c * cross * cross;
}

}  // namespace puppet::trainer
