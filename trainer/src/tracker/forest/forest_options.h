// How a forest grows (the recipe's [forest] table) and how its leaves vote.
#pragma once

#include <array>
#include <cstdint>

namespace puppet::trainer::tracker {

struct ForestOptions {
  int trees = 3;
  int max_depth = 20;          // nodes on a root-to-leaf path, the root counted
  int min_samples_split = 40;  // a node with fewer training pixels is a leaf
  int min_samples_leaf = 10;   // a split that leaves fewer on a side is not taken
  int candidates = 200;        // probe pairs tried per node
  int thresholds = 24;         // thresholds tried per pair
  int subset = 3000;           // training pixels a node's candidates are scored on
  int max_offset_mm = 900;     // probe offsets are drawn within +-this
  double zero_v_share = 0.35;  // share of candidates comparing a probe with the pixel itself
  double bag_share = 1.0;      // share of the training frames each tree sees
  // At most this many leaves per tree (0: no limit). When a level would pass it, only the
  // splits that gain the most (entropy gain times the pixels split) are made.
  std::size_t max_leaves = 0;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every core

  // The leaves' votes. A training pixel votes for a joint when the joint lies within the
  // joint's radius of it; a leaf's vote is the densest offset of its pixels' (mean shift,
  // bandwidth below), weighted by the share of the leaf's pixels whose offset lies within
  // twice the bandwidth of it.
  std::array<double, 20> vote_radius_mm{};  // 0: the default of the joint's kind
  double vote_bandwidth_mm = 60;
  // Only the pixels of the parts that may vote for a joint (parts_voting_for) learn to.
  bool votes_from_own_parts = false;
  double min_vote_weight = 0.05;
  int max_votes_per_leaf = 8;
};

// The default vote radius per Kinect v1 joint: larger for the torso joints, which no pixel
// lies on, than for the hands and feet.
std::array<double, 20> default_vote_radius_mm();

}  // namespace puppet::trainer::tracker
