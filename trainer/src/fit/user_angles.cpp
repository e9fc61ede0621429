#include "fit/user_angles.h"

#include <stdexcept>
#include <string>

#include "fit/torso_frame.h"
#include "skeleton/canonical_user.h"
#include "skeleton/eigen_view.h"
#include "skeleton/forward_kinematics.h"

namespace puppet::trainer {

namespace kv1 = formats::kv1;

namespace {

constexpr double kMinBoneMm = 1.0;
constexpr int kJoints = kv1::Count;
constexpr int kBoneChannels = 3;  // swing_a, swing_b, swing

// HipCenter, Spine and ShoulderCenter: the torso frame stands for all three.
bool is_trunk(int joint) {
  return joint == kv1::HipCenter || joint == kv1::Spine || joint == kv1::ShoulderCenter;
}

int first_channel(int joint) {
  return joint == kv1::HipCenter ? 0 : 3 + kBoneChannels * (joint - 1);
}

// The canonical rest pose's joint positions in kv1 order.
std::vector<formats::Vec3> canonical_positions() {
  const formats::JointSet& set = formats::kinect_v1();
  const formats::Skeleton skeleton = canonical_user_skeleton(set);
  const Pose pose = rest_pose(skeleton);
  std::vector<formats::Vec3> positions(kJoints);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    positions[static_cast<std::size_t>(set.find(skeleton.joints[i].name))] =
        from_eigen(pose.position[i]);
  }
  return positions;
}

std::array<UserBone, kJoints> make_bones() {
  const std::vector<int>& parents = formats::kinect_v1().parents;
  const std::vector<formats::Vec3> rest = canonical_positions();
  // In the rest pose every bone is at its reference, so every segment frame is the torso
  // frame and each r is simply the rest bone in torso coordinates.
  const Eigen::Matrix3d torso = torso_frame(rest).axes;
  std::array<UserBone, kJoints> bones;
  bones[kv1::HipCenter].reference = swing_basis(Eigen::Vector3d::UnitY());
  for (int j = 1; j < kJoints; ++j) {
    UserBone& bone = bones[static_cast<std::size_t>(j)];
    bone.joint = j;
    bone.parent = parents[static_cast<std::size_t>(j)];
    bone.torso_parent = is_trunk(bone.parent);
    const Eigen::Vector3d along = to_eigen(rest[static_cast<std::size_t>(j)]) -
                                  to_eigen(rest[static_cast<std::size_t>(bone.parent)]);
    bone.reference = swing_basis((torso.transpose() * along).normalized());
  }
  return bones;
}

std::array<std::string, kUserChannelCount> make_names() {
  const formats::JointSet& set = formats::kinect_v1();
  std::array<std::string, kUserChannelCount> names;
  names[0] = "HipCenter.lean_forward";
  names[1] = "HipCenter.lean_right";
  names[2] = "HipCenter.heading";
  for (int j = 1; j < kJoints; ++j) {
    const std::string& joint = set.names[static_cast<std::size_t>(j)];
    names[static_cast<std::size_t>(first_channel(j))] = joint + ".swing_a";
    names[static_cast<std::size_t>(first_channel(j) + 1)] = joint + ".swing_b";
    names[static_cast<std::size_t>(first_channel(j) + 2)] = joint + ".swing";
  }
  return names;
}

const std::array<std::string, kUserChannelCount>& names() {
  static const std::array<std::string, kUserChannelCount> table = make_names();
  return table;
}

void check_channel(int channel) {
  if (channel < 0 || channel >= kUserChannelCount) {
    throw std::invalid_argument("user channel " + std::to_string(channel) + " out of range 0.." +
                                std::to_string(kUserChannelCount - 1));
  }
}

}  // namespace

const std::array<UserBone, 20>& user_bones() {
  static const std::array<UserBone, kJoints> bones = make_bones();
  return bones;
}

UserChannels user_channels(const formats::UserFrame& frame) {
  if (frame.position_mm.size() != static_cast<std::size_t>(kJoints)) {
    throw std::invalid_argument("user angles need a Kinect v1 frame (20 joints), got " +
                                std::to_string(frame.position_mm.size()) + " positions");
  }
  const std::vector<formats::Vec3>& p = frame.position_mm;
  const TorsoFrame torso = torso_frame(p);
  UserChannels channels{};
  const TorsoAngles root = torso_angles(torso);
  channels[0] = root.lean_forward;
  channels[1] = root.lean_right;
  channels[2] = root.heading;
  // segment[j]: the frame of the segment that ends at joint j, carried from the frame its bone
  // is read in by the bone's swing (no twist).
  std::array<Eigen::Matrix3d, kJoints> segment;
  for (int j = 1; j < kJoints; ++j) {
    const UserBone& bone = user_bones()[static_cast<std::size_t>(j)];
    const Eigen::Matrix3d& in =
        bone.torso_parent ? torso.axes : segment[static_cast<std::size_t>(bone.parent)];
    const Eigen::Vector3d along = to_eigen(p[static_cast<std::size_t>(j)]) -
                                  to_eigen(p[static_cast<std::size_t>(bone.parent)]);
    const double length = along.norm();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();  // a bone under 1 mm: no swing
    if (length >= kMinBoneMm) {
      const Eigen::Vector3d d = in.transpose() * (along / length);
      v = swing_vector(bone.reference.r, d, bone.reference.a);
    }
    segment[static_cast<std::size_t>(j)] = in * rotation_matrix(v);
    channels[static_cast<std::size_t>(first_channel(j))] = v.dot(bone.reference.a);
    channels[static_cast<std::size_t>(first_channel(j) + 1)] = v.dot(bone.reference.b);
    // The swing angle itself: how far the bone has left its rest direction, whatever the
    // direction. Defined (and continuous) everywhere, the half turn included.
    channels[static_cast<std::size_t>(first_channel(j) + 2)] = v.norm();
  }
  return channels;
}

const char* user_channel_name(int channel) {
  check_channel(channel);
  return names()[static_cast<std::size_t>(channel)].c_str();
}

int find_user_channel(std::string_view name) {
  for (int c = 0; c < kUserChannelCount; ++c) {
    if (names()[static_cast<std::size_t>(c)] == name) return c;
  }
  return -1;
}

int user_channel_joint(int channel) {
  check_channel(channel);
  return channel < 3 ? kv1::HipCenter : 1 + (channel - 3) / kBoneChannels;
}

std::vector<int> user_channels_of_joint(int joint) {
  if (joint < 0 || joint >= kJoints) {
    throw std::invalid_argument("Kinect v1 joint " + std::to_string(joint) + " out of range");
  }
  if (joint == kv1::HipCenter) return {0, 1, 2};
  return {first_channel(joint), first_channel(joint) + 1, first_channel(joint) + 2};
}

std::uint32_t user_channel_joints(int channel) {
  // The torso frame reads the hips, the shoulders and ShoulderCenter.
  const std::uint32_t torso = (1u << kv1::HipLeft) | (1u << kv1::HipRight) |
                              (1u << kv1::ShoulderLeft) | (1u << kv1::ShoulderRight) |
                              (1u << kv1::ShoulderCenter);
  int joint = user_channel_joint(channel);
  if (joint == kv1::HipCenter) return torso;
  std::uint32_t read = 0;
  // A bone reads its two ends and, through the frame it is read in, every bone above it up
  // to the trunk.
  for (;;) {
    const UserBone& bone = user_bones()[static_cast<std::size_t>(joint)];
    read |= (1u << joint) | (1u << bone.parent);
    if (bone.torso_parent) return read | torso;
    joint = bone.parent;
  }
}

std::uint32_t seen_joints(const formats::UserFrame& frame) {
  std::uint32_t seen = 0;
  for (std::size_t j = 0; j < frame.state.size() && j < 32; ++j) {
    if (frame.state[j] != formats::TrackingState::NotTracked) seen |= 1u << j;
  }
  return seen;
}

}  // namespace puppet::trainer
