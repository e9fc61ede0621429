#include "tracker/export/tracker_defaults.h"

#include <cmath>

#include "tracker/body_parts.h"

namespace puppet::trainer::tracker {
namespace {

// Per joint: parent, mirror, bandwidth, bone bounds (from the parent), step limit; mm.
struct JointDefaults {
  std::int16_t parent, mirror;
  std::uint16_t bandwidth, bone_min, bone_max, max_step;
};

constexpr JointDefaults kJoints[20] = {
    {-1, 0, 80, 0, 0, 200},       // HipCenter
    {0, 1, 80, 20, 250, 200},     // Spine
    {1, 2, 80, 150, 500, 200},    // ShoulderCenter
    {2, 3, 80, 80, 300, 300},     // Head
    {2, 8, 65, 60, 280, 300},     // ShoulderLeft
    {4, 9, 65, 150, 400, 300},    // ElbowLeft
    {5, 10, 65, 120, 350, 300},   // WristLeft
    {6, 11, 65, 20, 150, 300},    // HandLeft
    {2, 4, 65, 60, 280, 300},     // ShoulderRight
    {8, 5, 65, 150, 400, 300},    // ElbowRight
    {9, 6, 65, 120, 350, 300},    // WristRight
    {10, 7, 65, 20, 150, 300},    // HandRight
    {0, 16, 65, 30, 180, 200},    // HipLeft
    {12, 17, 65, 200, 550, 300},  // KneeLeft
    {13, 18, 65, 200, 550, 300},  // AnkleLeft
    {14, 19, 65, 30, 200, 300},   // FootLeft
    {0, 12, 65, 30, 180, 200},    // HipRight
    {16, 13, 65, 200, 550, 300},  // KneeRight
    {17, 14, 65, 200, 550, 300},  // AnkleRight
    {18, 15, 65, 30, 200, 300},   // FootRight
};

constexpr double kFocalPx = 285.63;  // tracker-notes.md: the SDK's nominal, at 320 x 240

std::int32_t q16(double v) {
  return static_cast<std::int32_t>(std::lround(v * 65536.0));
}

}  // namespace

rtk::TrackerSettings default_tracker_settings() {
  rtk::TrackerSettings s{};
  s.width = rtk::kWidth;
  s.height = rtk::kHeight;
  s.part_count = kPartCount;
  s.joint_count = rtk::kJointCount;
  s.focal_q16 = q16(kFocalPx);
  s.center_x_q16 = q16(160);
  s.center_y_q16 = q16(120);
  s.min_depth_mm = 500;    // the Kinect v1 reads from about 0.8 m in its default range
  s.max_depth_mm = 4500;   // ... to about 4 m with usable noise (about 3 cm at 4 m)
  s.probe_far_mm = 10000;  // farther than anything real
  s.sample_pixels = 1024;
  s.background_frames = 30;      // one second
  s.background_margin_mm = 120;  // two depth steps at 4.5 m (about 59 mm each)
  s.floor_margin_mm = 80;
  s.min_person_pixels = 1500;  // a child at 4 m covers about twice that
  s.join_depth_mm = 100;
  s.lost_frames = 15;  // half a second
  s.vote_capacity = 512;
  s.mean_shift_iterations = 8;
  s.tracked_q15 = 13107;        // 0.40 of the joint's vote weight within its bandwidth
  s.inferred_q15 = 4915;        // 0.15
  s.smoothing_q15 = 16384;      // 0.5 for a still joint
  s.bone_tolerance_q15 = 8192;  // 25 % of the measured length
  s.max_tree_depth = 20;
  return s;
}

std::vector<rtk::TrackerJoint> default_tracker_joints() {
  std::vector<rtk::TrackerJoint> joints(rtk::kJointCount);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointDefaults& d = kJoints[j];
    // The legs below the hips by the chain: measured on MSR Action3D s09-s10 (trained on
    // s01-s04, s07-s08) the knees came within 10 cm in 0.29 of frames by their own votes and
    // 0.91 so; the arms keep their own (elbows 0.83 by their own votes, 0.73 by the chain).
    const bool leg = j == 13 || j == 14 || j == 15 || j == 17 || j == 18 || j == 19;
    // The arms' joints below the shoulders within their parents' reach (kJointWithinReach;
    // docs/tracker.md has the figures).
    const bool arm = j == 5 || j == 6 || j == 7 || j == 9 || j == 10 || j == 11;
    joints[j] = {d.parent,
                 d.mirror,
                 d.bandwidth,
                 d.bone_min,
                 d.bone_max,
                 d.max_step,
                 static_cast<std::uint16_t>(leg ? rtk::kJointSidesByChain
                                                : (arm ? rtk::kJointWithinReach : 0)),
                 0};
  }
  return joints;
}

std::vector<std::uint16_t> nominal_depth_table() {
  std::vector<std::uint16_t> table(rtk::kRawValues, 0);
  for (std::size_t raw = 0; raw + 1 < table.size(); ++raw) {
    const double denominator = static_cast<double>(raw) * -0.0030711016 + 3.3309495161;
    if (denominator <= 0) continue;
    const double mm = std::round(1000.0 / denominator);
    if (mm <= 65535) table[raw] = static_cast<std::uint16_t>(mm);
  }
  return table;
}

TrackerContents default_tracker_contents() {
  TrackerContents c;
  c.settings = default_tracker_settings();
  c.joints = default_tracker_joints();
  c.depth_table = nominal_depth_table();
  return c;
}

}  // namespace puppet::trainer::tracker
