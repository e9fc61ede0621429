// The values a tracker file starts from, shared by the trainer's fit (which then writes its
// forest and any setting it tunes) and the runtime's tests: the settings, the Kinect v1
// joints with their mirrors, bandwidths and bone bounds, and the nominal raw-to-mm table.
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/export/tracker_file.h"

namespace puppet::trainer::tracker {

// 320 x 240 at the SDK's nominal intrinsics (focal 285.63 px, centre (160, 120)), the
// trainer's 21 parts, 1024 samples, 512 votes per joint (docs/runtime/tracker.md says what
// each value does; models/TRACKER-FORMAT.md, their ranges). max_tree_depth is 20: a forest
// deeper than that must say so.
rtk::TrackerSettings default_tracker_settings();

// The 20 Kinect v1 joints: parents, left/right mirrors, a mean-shift bandwidth near Shotton
// et al.'s 65 mm (wider on the trunk and head, whose votes spread more), bone bounds wide
// enough for a child and a tall adult, a step limit of 9 m/s at 30 frames per second, and
// the knees, ankles and feet placed by the chain (kJointSidesByChain).
std::vector<rtk::TrackerJoint> default_tracker_joints();

// The Kinect v1's nominal disparity-to-depth rule, z = 1 / (raw * -0.0030711016 +
// 3.3309495161) m, in mm rounded to the nearest; 0 (no reading) for raw 2047, where the
// denominator is not positive, and where the depth passes 65535 mm.
std::vector<std::uint16_t> nominal_depth_table();

// The three above, and no forest.
TrackerContents default_tracker_contents();

}  // namespace puppet::trainer::tracker
