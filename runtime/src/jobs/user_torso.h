// The user's torso frame and root channels from Kinect v1 joint positions (docs/fit.md,
// "Torso frame" and "Root channels"), shared by UserAnglesJob and its tests. Internal.
#pragma once

#include "fixed/types.h"

namespace puppet::rt {

// Kinect v1 joints the torso reads (NUI_SKELETON_POSITION_INDEX order).
enum UserJoint : int {
  kUserHipCenter = 0,
  kUserShoulderCenter = 2,
  kUserShoulderLeft = 4,
  kUserShoulderRight = 8,
  kUserHipLeft = 12,
  kUserHipRight = 16,
};

// Columns l (the user's left), u (up the trunk), f = l x u (forward), unit vectors in q30,
// camera space. A user upright and facing the sensor has l = -X, u = +Y, f = -Z.
struct TorsoFrameQ30 {
  Vec3Q30 l, u, f;
};

// positions: the 20 joints in mm, each coordinate within +-2^24 (UserAnglesJob checks).
TorsoFrameQ30 user_torso_frame(const Vec3Mm* positions);

// HipCenter.lean_forward, lean_right, heading in angle_q28_t.
void user_root_channels(const TorsoFrameQ30& torso, angle_q28_t out[3]);

}  // namespace puppet::rt
