// The user's angle parameters: 60 channels from the 20 Kinect v1 joint positions of one
// frame (docs/fit.md). Channels 0-2 are the root's (HipCenter.lean_forward, lean_right,
// heading); then three per bone, in kv1 joint order of the bone's end joint: joint j >= 1
// owns channels 3 + 3 (j - 1) (".swing_a"), 4 + 3 (j - 1) (".swing_b") and 5 + 3 (j - 1)
// (".swing", the swing angle |v| >= 0). All in radians.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "fit/swing.h"
#include "model/recording.h"

namespace puppet::trainer {

constexpr int kUserChannelCount = 60;
using UserChannels = std::array<double, kUserChannelCount>;

// A bone of the Kinect v1 tree, parent -> joint, and its swing reference: r is the bone's
// direction in the canonical rest pose (skeleton/canonical_user.h), expressed in the frame
// the bone is read in; (a, b) the basis of swing_basis(r). The model file stores these.
struct UserBone {
  int joint = 0;              // kv1 joint at the bone's end
  int parent = -1;            // kv1 joint at its start; -1 for the root entry
  bool torso_parent = false;  // the parent is a trunk joint: the bone is read in the torso frame
  SwingBasis reference;
};

// Indexed by kv1 joint. Entry 0 (HipCenter) is the root, not a bone: parent -1, r = +Y.
const std::array<UserBone, 20>& user_bones();

// Throws std::invalid_argument unless the frame has 20 positions (a Kinect v1 frame).
// Positions must be finite (formats::Recording::validate checks that).
UserChannels user_channels(const formats::UserFrame& frame);

// "HipCenter.heading", "ElbowLeft.swing_a", ...; throws std::invalid_argument out of range.
const char* user_channel_name(int channel);
int find_user_channel(std::string_view name);            // -1 when no channel has that name
int user_channel_joint(int channel);                     // the kv1 joint that owns a channel
std::vector<int> user_channels_of_joint(int kv1_joint);  // 3 each

// Bit j set: the channel reads kv1 joint j's position (its bone, the frames it is read in).
std::uint32_t user_channel_joints(int channel);
// Bit j set: joint j of the frame is tracked or inferred (not NotTracked).
std::uint32_t seen_joints(const formats::UserFrame& frame);

}  // namespace puppet::trainer
