// A trained forest in the trainer's own form, before quantisation: per tree, split nodes in
// depth-first order (left child next, right child `next`), leaves with the parts of the
// training pixels that reached them and a vote per joint (an offset from the pixel's surface
// point to the joint, and the weight of that vote). Export turns it into the tracker file's
// records; the double-precision path (forest_predict.h) runs it as it is.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "model/geometry.h"
#include "tracker/body_parts.h"

namespace puppet::trainer::tracker {

// A share in (0, 1] as the tracker file stores it: 1..255 (1/255 each), at least 1.
int share_q8(double share);

struct SplitNode {
  std::int16_t u[2] = {0, 0}, v[2] = {0, 0};  // probe offsets, mm in the pixel's plane
  std::int16_t threshold_mm = 0;              // f < threshold: left
  bool leaf = false;
  std::uint32_t next = 0;  // split: the right child's index; leaf: the leaf's index
};

struct JointVoteD {
  int joint = 0;
  formats::Vec3 offset_mm;  // from the surface point to the joint
  double weight = 0;        // (0, 1]
};

struct LeafD {
  std::array<double, kPartCount> parts{};  // share of the training pixels per part
  std::uint32_t pixels = 0;                // training pixels that reached it
  std::vector<JointVoteD> votes;           // at most one per joint, in joint order
  int top_part() const;
  // The top part's share as the tracker file stores it: 1..255, 1/255 each.
  int top_part_q8() const;
};

struct TreeD {
  std::vector<SplitNode> nodes;  // nodes[0] is the root
  std::vector<LeafD> leaves;
  int depth() const;  // nodes on the longest root-to-leaf path
};

struct ForestD {
  std::vector<TreeD> trees;
};

}  // namespace puppet::trainer::tracker
