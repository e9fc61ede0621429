// User motion as a project names it, brought to the one form every later step takes: a
// formats::Recording on the Kinect v1 joint set. A puppet recording, its CSV form or a public
// dataset file loads as it is (Kinect v2 is reduced to v1); a mocap file ("walk.bvh#clip")
// becomes Kinect frames by forward kinematics with the project's joint map, or the CMU or
// Bandai Namco naming recognised.
#pragma once

#include <cstddef>
#include <string>

#include "model/recording.h"
#include "project/project.h"

namespace puppet::trainer {

// Throws formats::FormatError for a bad file, std::invalid_argument for a motion that cannot
// become Kinect v1 frames (an unknown joint set, a mocap skeleton with no map).
formats::Recording load_user_motion(const std::string& path, const std::string& clip,
                                    const formats::Project& project);

// Kinect v1 stays as it is; Kinect v2 keeps the 20 joints v1 also has (SpineBase, SpineMid
// and SpineShoulder stand in for HipCenter, Spine and ShoulderCenter). Anything else throws
// std::invalid_argument.
formats::Recording to_kinect_v1(const formats::Recording& recording);

// Frames [first, last] (inclusive) with the segments that overlap them, clipped and shifted.
// Throws std::invalid_argument naming `what` when the range lies outside the recording.
formats::Recording cut_frames(const formats::Recording& recording, std::size_t first,
                              std::size_t last, const std::string& what);

}  // namespace puppet::trainer
