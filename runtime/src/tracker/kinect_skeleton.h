// The Kinect v1 skeleton the tracker outputs (NUI_SKELETON_POSITION_INDEX order): each
// joint's parent, which the tracker file's joint records must repeat exactly.
#pragma once

#include <stdint.h>

namespace puppet::rt::tracker {

enum KinectJoint : uint8_t {
  kHipCenter,
  kSpine,
  kShoulderCenter,
  kHead,
  kShoulderLeft,
  kElbowLeft,
  kWristLeft,
  kHandLeft,
  kShoulderRight,
  kElbowRight,
  kWristRight,
  kHandRight,
  kHipLeft,
  kKneeLeft,
  kAnkleLeft,
  kFootLeft,
  kHipRight,
  kKneeRight,
  kAnkleRight,
  kFootRight,
};

// -1 for HipCenter; every parent is lower than its child, so index order is a walk from the
// root outwards.
constexpr int8_t kKinectParent[20] = {-1, 0,  1, 2,  2,  4,  5, 6,  2,  8,
                                      9,  10, 0, 12, 13, 14, 0, 16, 17, 18};

}  // namespace puppet::rt::tracker
