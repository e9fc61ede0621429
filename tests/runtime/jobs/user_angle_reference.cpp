#include "user_angle_reference.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "fit/user_angles.h"
#include "model/joint_sets.h"
#include "skeleton/canonical_user.h"
#include "skeleton/forward_kinematics.h"

namespace puppet::test {

namespace {

constexpr double kQ28 = 268435456.0;
constexpr double kDegrees = 57.29577951308232e6;  // micro-degrees per radian
constexpr double kPi = 3.14159265358979323846;

rt::Vec3Q30 to_q30(const Eigen::Vector3d& v) {
  auto c = [](double x) { return static_cast<int32_t>(std::lround(x * (1 << 30))); };
  return {c(v.x()), c(v.y()), c(v.z())};
}

// a - b wrapped into [-pi, pi] (the heading's two ends are one direction).
double wrapped(double a, double b) {
  double d = a - b;
  while (d > kPi) d -= 2 * kPi;
  while (d < -kPi) d += 2 * kPi;
  return d;
}

}  // namespace

std::array<rt::UserBoneRecord, rt::kUserBoneCount> quantised_user_bones() {
  std::array<rt::UserBoneRecord, rt::kUserBoneCount> table{};
  for (std::size_t i = 0; i < table.size(); ++i) {
    const trainer::UserBone& bone = trainer::user_bones()[i + 1];
    rt::UserBoneRecord& r = table[i];
    r.r = to_q30(bone.reference.r);
    r.a = to_q30(bone.reference.a);
    r.b = to_q30(bone.reference.b);
    r.joint = static_cast<uint8_t>(bone.joint);
    r.parent = static_cast<uint8_t>(bone.parent);
    r.flags = bone.torso_parent ? rt::kUserBoneTorsoParent : 0;
  }
  return table;
}

std::vector<Eigen::Vector3d> canonical_rest_positions() {
  const formats::JointSet& set = formats::kinect_v1();
  const formats::Skeleton skeleton = trainer::canonical_user_skeleton(set);
  const trainer::Pose pose = trainer::rest_pose(skeleton);
  std::vector<Eigen::Vector3d> positions(rt::kUserJointCount);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    positions[static_cast<std::size_t>(set.find(skeleton.joints[i].name))] = pose.position[i];
  }
  return positions;
}

std::array<rt::Vec3Mm, rt::kUserJointCount> to_mm(const std::vector<Eigen::Vector3d>& p) {
  std::array<rt::Vec3Mm, rt::kUserJointCount> out{};
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = {static_cast<int32_t>(std::lround(p[j].x())),
              static_cast<int32_t>(std::lround(p[j].y())),
              static_cast<int32_t>(std::lround(p[j].z()))};
  }
  return out;
}

UserAngleErrors::UserAngleErrors() : bones_(quantised_user_bones()) {
  const formats::JointSet& set = formats::kinect_v1();
  swing_channel_[0] = -1;
  for (std::size_t j = 1; j < rt::kUserJointCount; ++j) {
    swing_channel_[j] = trainer::find_user_channel(set.names[j] + ".swing");
  }
}

void UserAngleErrors::add(const std::array<rt::Vec3Mm, rt::kUserJointCount>& frame, long long id) {
  ++frames_;
  rt::angle_q28_t channels[rt::kUserChannelCount];
  rt::UserAnglesJob job;
  job.positions = {frame.data(), frame.size()};
  job.bones = {bones_.data(), bones_.size()};
  job.channels = {channels, rt::kUserChannelCount};
  REQUIRE(job.Run());
  formats::UserFrame user;
  for (const rt::Vec3Mm& p : frame) {
    user.position_mm.push_back({double(p.x), double(p.y), double(p.z)});
    user.state.push_back(formats::TrackingState::Tracked);
  }
  const trainer::UserChannels reference = trainer::user_channels(user);
  auto got = [&](std::size_t c) { return channels[c] / kQ28; };
  lean_.add((got(0) - reference[0]) * kDegrees, {id, 0});
  lean_.add((got(1) - reference[1]) * kDegrees, {id, 1});
  heading_.add(wrapped(got(2), reference[2]) * kDegrees, {id, 2});
  for (int j = 1; j < static_cast<int>(rt::kUserJointCount); ++j) {
    const std::vector<int> theirs = trainer::user_channels_of_joint(j);
    const std::size_t ours = rt::user_bone_first_channel(static_cast<std::size_t>(j));
    const double a = reference[static_cast<std::size_t>(theirs[0])];
    const double b = reference[static_cast<std::size_t>(theirs[1])];
    swing_ab_.add((got(ours) - a) * kDegrees, {id, j, 0});
    swing_ab_.add((got(ours + 1) - b) * kDegrees, {id, j, 1});
    const int s = swing_channel_[static_cast<std::size_t>(j)];
    const double theta = s >= 0 ? reference[static_cast<std::size_t>(s)] : std::hypot(a, b);
    swing_.add((got(ours + 2) - theta) * kDegrees, {id, j, 2});
  }
}

void UserAngleErrors::print() const {
  std::printf("[measured] user angles over %lld frames; the trainer %s\n", frames_,
              trainer_has_swing_channel() ? "has .swing channels (compared directly)"
                                          : "has no .swing channel yet (theta compared with "
                                            "hypot(swing_a, swing_b))");
  lean_.print();
  heading_.print();
  swing_ab_.print();
  swing_.print();
}

double UserAngleErrors::worst() const {
  return std::max(std::max(lean_.worst(), heading_.worst()),
                  std::max(swing_ab_.worst(), swing_.worst()));
}

}  // namespace puppet::test
