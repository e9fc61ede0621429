// A mocap skeleton standing in for a Kinect user: any Motion of a Skeleton becomes a
// formats::Recording on a Kinect joint set, so BVH clips can serve as paired examples and
// classifier examples, and tests can drive the runtime with known motions.
//
// Per frame, forward kinematics gives every source joint's position in the mocap's root
// space; each target joint takes the position of the source joint the name map gives it.
//
// The transform into Kinect camera space (+Y up, +Z from the sensor toward the user, +X
// toward the sensor's left, so the user's right side has the larger X). The mocap world is
// taken as the data conventionally is: +Y up, floor at y = 0, the actor facing +Z (which
// puts the actor's right at -X). The actor is turned to face the sensor, i.e. a half turn
// about the vertical, and stood `distance_mm` in front of it:
//
//   c = s * p                                      mocap units -> millimetres
//   camera.x = -(c.x - r.x)
//   camera.y =   c.y - camera_height_mm            the floor lies camera_height_mm below the lens
//   camera.z = -(c.z - r.z) + distance_mm
//
// with r = s * (the root joint's position in the first frame), so the actor starts on the
// sensor's axis at distance_mm (with `recenter` false, r = 0 and the mocap origin is put
// there instead). The actor's forward (+Z) becomes camera -Z (toward the sensor); the
// actor's right (-X) becomes camera +X. A walk along +Z in the data approaches the sensor.
//
// Unmapped target joints are NotTracked and placed at their parent's position (in the
// target joint set's tree; a root is placed at the source root). Mapped joints are Tracked.
#pragma once

#include <optional>
#include <string>

#include "model/joint_sets.h"
#include "model/motion.h"
#include "model/recording.h"
#include "model/skeleton.h"
#include "project/joint_map.h"

namespace puppet::trainer {

struct UserFramesOptions {
  formats::JointSet joints = formats::kinect_v1();  // the target joint set
  double scale_to_mm = 1;          // source units -> millimetres (10 for centimetres)
  double distance_mm = 2500;       // sensor to the actor's starting root, along camera Z
  double camera_height_mm = 1000;  // the sensor's height above the mocap floor (y = 0)
  bool recenter = true;            // put the first frame's root on the sensor's axis
};

// Throws std::invalid_argument when the motion does not belong to the skeleton, the options
// are not finite and positive where they must be, or the map names a target joint not in
// the joint set or a source joint not in the skeleton.
formats::Recording user_frames_from_motion(const formats::Skeleton& skeleton,
                                           const formats::Motion& motion,
                                           const formats::JointNameMap& map,
                                           const UserFramesOptions& options = {});

// The Kinect v1 map for the human mocap namings puppet knows, recognised by their joint
// names: the CMU BVH conversion (Hips, LeftHip, LeftKnee, ..., lhand) and the Bandai Namco
// Research Motion dataset (Hips, Spine, Chest, Neck, Head, UpperArm_L, ..., Toes_L).
// std::nullopt when the skeleton has neither naming.
std::optional<formats::JointNameMap> guess_kinect_v1_map(const formats::Skeleton& skeleton);

}  // namespace puppet::trainer
