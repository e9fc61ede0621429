// The user's torso frame and the root channels (lean and heading), from Kinect v1 joint
// positions alone (docs/fit.md, "Torso frame" and "Root channels").
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/geometry.h"

namespace puppet::trainer {

struct TorsoFrame {
  // Columns l (toward the user's left), u (up the trunk), f = l x u (the user's forward), in
  // camera space. A user upright and facing the sensor has l = -X, u = +Y, f = -Z.
  Eigen::Matrix3d axes;
  bool up_fallback = false;       // |S - H| < 1 mm: u = +Y
  bool lateral_fallback = false;  // the lateral direction had < 1 mm across u: -X (or +Z)
};

// positions: the 20 Kinect v1 joints in mm (formats::kv1 order).
TorsoFrame torso_frame(const std::vector<formats::Vec3>& positions_mm);

// The torso's turn from the rest frame as a twist about +Y (heading) followed by the minimal
// swing taking +Y to u (lean), the swing read on the heading-turned -X and -Z axes.
struct TorsoAngles {
  double lean_forward = 0;  // radians; > 0 leaning toward the user's forward
  double lean_right = 0;    // radians; > 0 leaning toward the user's right
  double heading = 0;       // radians in (-pi, pi], about +Y; 0 facing the sensor
};

TorsoAngles torso_angles(const TorsoFrame& frame);

}  // namespace puppet::trainer
