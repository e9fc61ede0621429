#include "classify/body_normaliser.h"

#include <algorithm>
#include <cmath>

#include "model/joint_sets.h"

namespace puppet::trainer {

namespace kv1 = formats::kv1;
using formats::TrackingState;
using formats::UserFrame;
using formats::Vec3;

namespace {

// Stand-ins for the two midpoints the trunk needs.
constexpr int kMidHips = -1;
constexpr int kMidShoulders = -2;

struct Bone {
  const char* name;
  int from, to;
  Vec3 rest;  // direction before the bone is first seen: a person standing, arms down
};

const std::array<Bone, kPoseBones> kBones = {{
    {"upper_arm_left", kv1::ShoulderLeft, kv1::ElbowLeft, {0, -1, 0}},
    {"forearm_left", kv1::ElbowLeft, kv1::WristLeft, {0, -1, 0}},
    {"upper_arm_right", kv1::ShoulderRight, kv1::ElbowRight, {0, -1, 0}},
    {"forearm_right", kv1::ElbowRight, kv1::WristRight, {0, -1, 0}},
    {"thigh_left", kv1::HipLeft, kv1::KneeLeft, {0, -1, 0}},
    {"shin_left", kv1::KneeLeft, kv1::AnkleLeft, {0, -1, 0}},
    {"thigh_right", kv1::HipRight, kv1::KneeRight, {0, -1, 0}},
    {"shin_right", kv1::KneeRight, kv1::AnkleRight, {0, -1, 0}},
    {"trunk", kMidHips, kMidShoulders, {0, 1, 0}},
    {"neck", kMidShoulders, kv1::Head, {0, 1, 0}},
    {"shoulders", kv1::ShoulderLeft, kv1::ShoulderRight, {1, 0, 0}},
}};

const std::array<const char*, kPoseBones> kBoneNames = [] {
  std::array<const char*, kPoseBones> names{};
  for (std::size_t i = 0; i < kPoseBones; ++i) names[i] = kBones[i].name;
  return names;
}();

bool tracked(const UserFrame& f, int joint) {
  if (joint == kMidHips) return tracked(f, kv1::HipLeft) && tracked(f, kv1::HipRight);
  if (joint == kMidShoulders)
    return tracked(f, kv1::ShoulderLeft) && tracked(f, kv1::ShoulderRight);
  return f.state[static_cast<std::size_t>(joint)] != TrackingState::NotTracked;
}

Vec3 at(const UserFrame& f, int joint) {
  if (joint == kMidHips) return (at(f, kv1::HipLeft) + at(f, kv1::HipRight)) * 0.5;
  if (joint == kMidShoulders) return (at(f, kv1::ShoulderLeft) + at(f, kv1::ShoulderRight)) * 0.5;
  return f.position_mm[static_cast<std::size_t>(joint)];
}

constexpr int kSizeBones[8][2] = {
    {kv1::ShoulderLeft, kv1::ElbowLeft},   {kv1::ElbowLeft, kv1::WristLeft},
    {kv1::ShoulderRight, kv1::ElbowRight}, {kv1::ElbowRight, kv1::WristRight},
    {kv1::HipLeft, kv1::KneeLeft},         {kv1::KneeLeft, kv1::AnkleLeft},
    {kv1::HipRight, kv1::KneeRight},       {kv1::KneeRight, kv1::AnkleRight}};

bool has_joints(const UserFrame& frame) {
  return frame.position_mm.size() >= static_cast<std::size_t>(kv1::Count) &&
         frame.state.size() == frame.position_mm.size();
}

}  // namespace

const std::array<const char*, kPoseBones>& pose_bone_names() {
  return kBoneNames;
}

double frame_body_size_mm(const UserFrame& frame) {
  if (!has_joints(frame)) return 0;
  double sum = 0;
  for (const auto& bone : kSizeBones) {
    if (!tracked(frame, bone[0]) || !tracked(frame, bone[1])) return 0;
    sum += norm(at(frame, bone[1]) - at(frame, bone[0]));
  }
  if (!tracked(frame, kMidHips) || !tracked(frame, kMidShoulders)) return 0;
  sum += norm(at(frame, kv1::ShoulderRight) - at(frame, kv1::ShoulderLeft));
  sum += norm(at(frame, kMidShoulders) - at(frame, kMidHips));
  return sum / 10;
}

BodyNormaliser::BodyNormaliser(const BodyNormaliserSettings& settings) : settings_(settings) {
  reset();
}

void BodyNormaliser::reset() {
  has_body_ = false;
  restarted_ = false;
  refused_in_row_ = 0;
  size_samples_ = 0;
  size_ = 0;
  lateral_x_ = lateral_z_ = 0;
  heading_x_ = 1;
  heading_z_ = 0;
  root_ = {};
  for (std::size_t i = 0; i < kPoseBones; ++i) {
    for (int axis = 0; axis < 3; ++axis)
      pose_[3 * i + static_cast<std::size_t>(axis)] = kBones[i].rest[axis];
  }
}

bool BodyNormaliser::step(const UserFrame& frame) {
  restarted_ = false;
  // The torso (both hips, both shoulders) carries the root, the heading and the trunk.
  bool accept = has_joints(frame) && tracked(frame, kMidHips) && tracked(frame, kMidShoulders);
  if (accept && has_body_) accept = norm(at(frame, kMidHips) - root_) <= settings_.root_jump_mm;
  // A new body needs a first size estimate: every bone of it seen.
  if (accept && !has_body_ && frame_body_size_mm(frame) <= 0) accept = false;
  if (!accept) {
    if (++refused_in_row_ >= settings_.max_hold_frames && has_body_) reset();
    return false;
  }
  refused_in_row_ = 0;
  if (!has_body_) restarted_ = true;
  update_size(frame);
  update_heading(frame);
  root_ = at(frame, kMidHips);
  update_pose(frame);
  has_body_ = true;
  return true;
}

void BodyNormaliser::update_size(const UserFrame& frame) {
  const double m = frame_body_size_mm(frame);
  if (m <= 0) return;
  // A flying joint stretches one bone; the mean of ten moves far only when the tracker
  // has lost the body, and then the estimate should not follow.
  if (size_samples_ >= 8 && (m > 2 * size_ || m < 0.5 * size_)) return;
  if (size_samples_ < static_cast<std::size_t>(settings_.size_frames)) ++size_samples_;
  size_ += (m - size_) / static_cast<double>(size_samples_);
}

void BodyNormaliser::update_heading(const UserFrame& frame) {
  const Vec3 lateral = (at(frame, kv1::ShoulderRight) - at(frame, kv1::ShoulderLeft)) +
                       (at(frame, kv1::HipRight) - at(frame, kv1::HipLeft));
  const double rate = has_body_ ? 1 / settings_.heading_frames : 1;
  lateral_x_ += (lateral.x - lateral_x_) * rate;
  lateral_z_ += (lateral.z - lateral_z_) * rate;
  const double length = std::sqrt(lateral_x_ * lateral_x_ + lateral_z_ * lateral_z_);
  // A body seen edge-on has no usable lateral line: keep the last heading.
  if (length < 1) return;
  heading_x_ = lateral_x_ / length;
  heading_z_ = lateral_z_ / length;
}

Vec3 BodyNormaliser::to_body(const Vec3& v) const {
  return {heading_x_ * v.x + heading_z_ * v.z, v.y, -heading_z_ * v.x + heading_x_ * v.z};
}

void BodyNormaliser::update_pose(const UserFrame& frame) {
  for (std::size_t i = 0; i < kPoseBones; ++i) {
    const Bone& bone = kBones[i];
    // A lost or collapsed bone keeps its last direction.
    if (!tracked(frame, bone.from) || !tracked(frame, bone.to)) continue;
    const Vec3 d = to_body(at(frame, bone.to) - at(frame, bone.from));
    const double length = norm(d);
    if (length < settings_.min_bone_mm) continue;
    for (int axis = 0; axis < 3; ++axis)
      pose_[3 * i + static_cast<std::size_t>(axis)] = d[axis] / length;
  }
}

}  // namespace puppet::trainer
