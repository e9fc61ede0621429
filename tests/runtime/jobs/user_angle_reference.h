// The trainer's double-precision user angles (fit/user_angles.h) as the reference for
// UserAnglesJob: its bone table quantised as the model writer does, and a comparison of both
// on one frame of whole-millimetre positions, channel by channel.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "error_stats.h"
#include "jobs/user_angles_job.h"

namespace puppet::test {

// trainer::user_bones()[1..19], each vector component round(x * 2^30).
std::array<rt::UserBoneRecord, rt::kUserBoneCount> quantised_user_bones();

// The goal for every user channel: 0.05 degrees, in the unit UserAngleErrors reports.
constexpr double kUserAngleGoalMicroDegrees = 50000;

// The canonical rest pose (skeleton/canonical_user.h) in kv1 order, mm.
std::vector<Eigen::Vector3d> canonical_rest_positions();

// Positions rounded to whole mm, as the runtime receives them.
std::array<rt::Vec3Mm, rt::kUserJointCount> to_mm(const std::vector<Eigen::Vector3d>& p);

// Worst errors of UserAnglesJob against trainer::user_channels, in micro-degrees, by kind. The
// trainer's layout is found by channel name, so this works with its 41-channel layout (no
// ".swing" channel: theta is then compared with hypot(swing_a, swing_b) of the trainer) and
// with the 60-channel one.
class UserAngleErrors {
 public:
  UserAngleErrors();
  // Runs both on the frame; `id` identifies it in the printed worst case.
  void add(const std::array<rt::Vec3Mm, rt::kUserJointCount>& frame, long long id);
  void print() const;
  double worst() const;
  bool trainer_has_swing_channel() const { return swing_channel_[1] >= 0; }
  long long frames() const { return frames_; }

 private:
  std::array<rt::UserBoneRecord, rt::kUserBoneCount> bones_;
  std::array<int, rt::kUserJointCount> swing_channel_{};  // the trainer's ".swing", or -1
  WorstError lean_{"HipCenter.lean_forward, lean_right (micro-degrees)"};
  WorstError heading_{"HipCenter.heading (micro-degrees)"};
  WorstError swing_ab_{"swing_a, swing_b (micro-degrees)"};
  WorstError swing_{"swing theta (micro-degrees)"};
  long long frames_ = 0;
};

}  // namespace puppet::test
