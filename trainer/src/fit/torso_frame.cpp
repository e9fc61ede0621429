#include "fit/torso_frame.h"

#include <cmath>

#include "fit/swing.h"
#include "model/joint_sets.h"
#include "skeleton/eigen_view.h"

namespace puppet::trainer {

namespace kv1 = formats::kv1;

namespace {

constexpr double kMinLengthMm = 1.0;

// The part of w perpendicular to the unit u, when it is at least 1 mm long.
bool lateral_axis(const Eigen::Vector3d& w, const Eigen::Vector3d& u, Eigen::Vector3d* l) {
  const Eigen::Vector3d across = w - w.dot(u) * u;
  if (across.norm() < kMinLengthMm) return false;
  *l = across.normalized();
  return true;
}

}  // namespace

TorsoFrame torso_frame(const std::vector<formats::Vec3>& p) {
  TorsoFrame frame;
  // The pelvis point is the hips' midpoint: HipCenter is mostly inferred and sits behind it.
  const Eigen::Vector3d hips = 0.5 * (to_eigen(p[kv1::HipLeft]) + to_eigen(p[kv1::HipRight]));
  const Eigen::Vector3d trunk = to_eigen(p[kv1::ShoulderCenter]) - hips;
  Eigen::Vector3d u = Eigen::Vector3d::UnitY();
  if (trunk.norm() >= kMinLengthMm) {
    u = trunk.normalized();
  } else {
    frame.up_fallback = true;
  }
  // Shoulders and hips both span the body; their sum is steadier than either.
  const Eigen::Vector3d across = to_eigen(p[kv1::ShoulderLeft]) - to_eigen(p[kv1::ShoulderRight]) +
                                 to_eigen(p[kv1::HipLeft]) - to_eigen(p[kv1::HipRight]);
  Eigen::Vector3d l;
  if (!lateral_axis(across, u, &l)) {
    frame.lateral_fallback = true;
    // -X in mm (a facing user's left); +Z when u itself lies within 1 mrad of the X axis.
    if (!lateral_axis(Eigen::Vector3d(-1000, 0, 0), u, &l)) {
      lateral_axis(Eigen::Vector3d(0, 0, 1000), u, &l);
    }
  }
  frame.axes.col(0) = l;
  frame.axes.col(1) = u;
  frame.axes.col(2) = l.cross(u);
  return frame;
}

TorsoAngles torso_angles(const TorsoFrame& frame) {
  const Eigen::Vector3d l = frame.axes.col(0);
  const Eigen::Vector3d u = frame.axes.col(1);
  // The torso's turn from its rest frame is split into a twist about +Y (the heading) applied
  // first and the minimal swing taking +Y to u (the lean) after it. Undoing the swing puts l
  // back in the horizontal plane, where l = R_y(psi) (-X) = (-cos psi, 0, sin psi). Reading
  // l itself instead would let a lean on both axes at once move the heading.
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d lean = swing_vector(up, u, -Eigen::Vector3d::UnitX());
  const Eigen::Vector3d level = rotation_matrix(-lean) * l;
  TorsoAngles angles;
  angles.heading = std::atan2(level.z(), -level.x());
  if (angles.heading == -formats::kPi) angles.heading = formats::kPi;  // atan2(-0, -1)
  const double c = std::cos(angles.heading), s = std::sin(angles.heading);
  const Eigen::Vector3d a(-c, 0, s);   // R_y(psi) (-X)
  const Eigen::Vector3d b(-s, 0, -c);  // R_y(psi) (-Z)
  angles.lean_forward = lean.dot(a);
  angles.lean_right = lean.dot(b);
  return angles;
}

}  // namespace puppet::trainer
