#include "tracker/export/export_forest.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tracker/export/tracker_defaults.h"

namespace puppet::trainer::tracker {
namespace {

std::uint64_t padded(std::uint64_t n) {
  return (n + 7) & ~std::uint64_t{7};
}

std::int16_t to_i16(double v) {
  return static_cast<std::int16_t>(std::clamp<long>(std::lround(v), -32767, 32767));
}

std::uint16_t to_q15(double v) {
  return static_cast<std::uint16_t>(std::clamp<long>(std::lround(v * 32768), 0, 32768));
}

std::int32_t to_q16(double v) {
  return static_cast<std::int32_t>(std::lround(v * 65536.0));
}

void apply_runtime(rtk::TrackerSettings& s, std::vector<rtk::TrackerJoint>& joints,
                   const formats::TrackerRecipe& recipe, const DepthCamera& camera) {
  const auto& r = recipe.runtime;
  s.focal_q16 = to_q16(camera.focal_px);
  s.center_x_q16 = to_q16(camera.center_x);
  s.center_y_q16 = to_q16(camera.center_y);
  s.sample_pixels = static_cast<std::uint16_t>(r.sample_pixels);
  s.vote_capacity = static_cast<std::uint16_t>(r.vote_capacity);
  s.mean_shift_iterations = static_cast<std::uint16_t>(r.mean_shift_iterations);
  s.background_frames = static_cast<std::uint16_t>(r.background_frames);
  s.background_margin_mm = static_cast<std::uint16_t>(r.background_margin_mm);
  s.floor_margin_mm = static_cast<std::uint16_t>(r.floor_margin_mm);
  s.min_person_pixels = static_cast<std::uint16_t>(r.min_person_pixels);
  s.join_depth_mm = static_cast<std::uint16_t>(r.join_depth_mm);
  s.lost_frames = static_cast<std::uint16_t>(r.lost_frames);
  s.tracked_q15 = to_q15(r.tracked_confidence);
  s.inferred_q15 = to_q15(r.inferred_confidence);
  s.smoothing_q15 = to_q15(r.smoothing);
  s.bone_tolerance_q15 = to_q15(r.bone_tolerance);
  for (auto& j : joints) {
    if (r.bandwidth_mm > 0)
      j.bandwidth_mm = static_cast<std::uint16_t>(std::lround(r.bandwidth_mm));
    if (!r.legs_by_chain) j.flags &= static_cast<std::uint16_t>(~rtk::kJointSidesByChain);
    if (!r.arms_within_reach) j.flags &= static_cast<std::uint16_t>(~rtk::kJointWithinReach);
  }
}

}  // namespace

std::uint64_t tracker_file_size(std::size_t trees, std::size_t nodes, std::size_t leaves,
                                std::size_t votes) {
  constexpr std::uint64_t kSections = 7;
  return padded(32 + 16 * kSections) + padded(sizeof(rtk::TrackerSettings)) +
         padded(20 * sizeof(rtk::TrackerJoint)) + padded(trees * sizeof(rtk::TreeEntry)) +
         padded(nodes * sizeof(rtk::TreeNode)) + padded(leaves * sizeof(rtk::TreeLeaf)) +
         padded(votes * sizeof(rtk::JointVote)) + padded(rtk::kRawValues * 2);
}

std::size_t fit_votes_to_budget(ForestD& forest, std::uint64_t budget_bytes) {
  std::size_t nodes = 0, leaves = 0, votes = 0;
  for (const TreeD& t : forest.trees) {
    nodes += t.nodes.size(), leaves += t.leaves.size();
    for (const LeafD& l : t.leaves) votes += l.votes.size();
  }
  const std::uint64_t base = tracker_file_size(forest.trees.size(), nodes, leaves, 0);
  if (base > budget_bytes) {
    throw std::invalid_argument("the forest's nodes and leaves alone take " + std::to_string(base) +
                                " bytes, over the recipe's budget of " +
                                std::to_string(budget_bytes) +
                                " (fewer or shallower trees, or a larger min_samples_leaf)");
  }
  if (tracker_file_size(forest.trees.size(), nodes, leaves, votes) <= budget_bytes) return 0;
  std::size_t kept = static_cast<std::size_t>((budget_bytes - base) / sizeof(rtk::JointVote));
  while (kept > 0 && tracker_file_size(forest.trees.size(), nodes, leaves, kept) > budget_bytes)
    --kept;
  // The heaviest `kept` votes stay; at the lightest weight kept, the first in file order.
  std::vector<double> weights;
  for (const TreeD& t : forest.trees) {
    for (const LeafD& l : t.leaves) {
      for (const JointVoteD& v : l.votes) weights.push_back(v.weight);
    }
  }
  std::vector<double> sorted = weights;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(kept), sorted.end(),
                   std::greater<double>());
  const double floor_weight = sorted[kept];
  std::size_t above = 0;
  for (double w : weights) above += w > floor_weight ? 1 : 0;
  std::size_t at_floor = kept - std::min(kept, above);  // floor-weight votes that still fit
  std::size_t dropped = 0;
  for (TreeD& t : forest.trees) {
    for (LeafD& l : t.leaves) {
      std::vector<JointVoteD> keep;
      for (const JointVoteD& v : l.votes) {
        const bool stays = v.weight > floor_weight || (v.weight == floor_weight && at_floor > 0);
        if (v.weight == floor_weight && stays) --at_floor;
        if (stays) {
          keep.push_back(v);
        } else {
          ++dropped;
        }
      }
      l.votes = std::move(keep);
    }
  }
  return dropped;
}

TrackerContents export_forest(const ForestD& forest, const formats::TrackerRecipe& recipe,
                              const DepthCamera& camera, ExportSummary* summary) {
  TrackerContents c = default_tracker_contents();
  apply_runtime(c.settings, c.joints, recipe, camera);
  int depth = 0;
  for (const TreeD& t : forest.trees) depth = std::max(depth, t.depth());
  if (depth > rtk::kMaxTreeDepth) {
    throw std::invalid_argument("the forest is " + std::to_string(depth) +
                                " nodes deep; the tracker file takes at most 32");
  }
  c.settings.max_tree_depth = static_cast<std::uint16_t>(std::max(depth, 1));
  for (const TreeD& t : forest.trees) {
    rtk::TreeEntry e{
        static_cast<std::uint32_t>(c.nodes.size()), static_cast<std::uint32_t>(t.nodes.size()),
        static_cast<std::uint32_t>(c.leaves.size()), static_cast<std::uint32_t>(t.leaves.size())};
    c.trees.push_back(e);
    for (const SplitNode& n : t.nodes) {
      rtk::TreeNode r{};
      r.u[0] = n.u[0], r.u[1] = n.u[1], r.v[0] = n.v[0], r.v[1] = n.v[1];
      r.threshold_mm = n.threshold_mm;
      r.flags = n.leaf ? rtk::kNodeLeaf : 0;
      r.next = n.next;
      c.nodes.push_back(r);
    }
    for (const LeafD& l : t.leaves) {
      rtk::TreeLeaf r{};
      r.first_vote = static_cast<std::uint32_t>(c.votes.size());
      r.part = static_cast<std::uint8_t>(l.top_part());
      r.part_q8 = static_cast<std::uint8_t>(l.top_part_q8());
      for (const JointVoteD& v : l.votes) {
        rtk::JointVote q{};
        q.offset_mm[0] = to_i16(v.offset_mm.x);
        q.offset_mm[1] = to_i16(v.offset_mm.y);
        q.offset_mm[2] = to_i16(v.offset_mm.z);
        q.joint = static_cast<std::uint8_t>(v.joint);
        q.weight_q8 = static_cast<std::uint8_t>(share_q8(v.weight));
        c.votes.push_back(q);
      }
      r.vote_count = static_cast<std::uint8_t>(c.votes.size() - r.first_vote);
      c.leaves.push_back(r);
    }
  }
  if (tracker_file_size(c.trees.size(), c.nodes.size(), c.leaves.size(), c.votes.size()) >
      recipe.budget_bytes) {
    throw std::invalid_argument("the forest takes more than the recipe's budget of " +
                                std::to_string(recipe.budget_bytes) +
                                " bytes (fit_votes_to_budget first)");
  }
  if (summary) {
    summary->nodes = c.nodes.size(), summary->leaves = c.leaves.size(),
    summary->votes = c.votes.size();
    summary->max_depth = depth;
    summary->bytes =
        tracker_file_size(c.trees.size(), c.nodes.size(), c.leaves.size(), c.votes.size());
  }
  return c;
}

}  // namespace puppet::trainer::tracker
