// The joints from their votes, in doubles, exactly as the runtime's mean-shift job places
// them (runtime/src/tracker/mean_shift_job.h, docs/runtime/tracker.md "Votes and mean
// shift"): a flat kernel (the ball of the joint's bandwidth), two seeds (the votes' weighted
// mean and the heaviest vote, the first on a tie; the runtime's third, last frame's place,
// has no counterpart in one frame), each moved to the weighted mean of the votes in its ball
// until it stops moving or `iterations` moves are made, a seed within an eighth of the
// bandwidth (each axis) of a mode already reached not climbed; the mode whose ball holds the
// most weight wins, the earlier seed on a tie. The legs' pairs by the chain the same way:
// the densest mode of both lists read as one, then of the votes farther than twice the
// bandwidth from it; the sides by the parents placed this frame (the runtime also weighs
// where the pair was last frame, which one frame does not have). A joint within its parent's
// reach reads only the votes that near the parent.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "model/geometry.h"

namespace puppet::trainer::tracker {

struct VoteD {
  formats::Vec3 at;
  double weight = 0;
};

struct JointEstimate {
  formats::Vec3 position_mm;
  double confidence = 0;  // the share of the joint's vote weight in the mode's ball
  bool voted = false;
};

// The Kinect v1 joints' parents and mirrors (kinect_skeleton.h, tracker_defaults.cpp).
struct JointTree {
  std::array<int, 20> parent{}, mirror{};
};
const JointTree& kinect_joint_tree();

// The knees, ankles and feet (the runtime's kJointSidesByChain on the default joints).
constexpr std::uint32_t kLegsByChain =
    (1u << 13) | (1u << 14) | (1u << 15) | (1u << 17) | (1u << 18) | (1u << 19);

// The elbows, wrists and hands (the runtime's kJointWithinReach on the default joints).
constexpr std::uint32_t kArmsWithinReach =
    (1u << 5) | (1u << 6) | (1u << 7) | (1u << 9) | (1u << 10) | (1u << 11);

struct JointModeOptions {
  std::array<double, 20> bandwidth_mm{};  // > 0
  int iterations = 8;
  // Bit j: j is placed with its mirror (both bits set, the same bandwidth, parents off the
  // midline).
  std::uint32_t by_chain = 0;
  // Bit j: j's mode only from its votes within reach_mm[j] of its parent as placed (when the
  // parent has votes): the runtime's bone_max_mm + bandwidth_mm.
  std::uint32_t within_reach = 0;
  std::array<double, 20> reach_mm{};
};

// votes[j]: joint j's votes in arrival order.
std::array<JointEstimate, 20> joint_modes(const std::array<std::vector<VoteD>, 20>& votes,
                                          const JointModeOptions& options);

}  // namespace puppet::trainer::tracker
