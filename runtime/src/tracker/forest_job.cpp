#include "tracker/forest_job.h"

#include <stddef.h>

#include "tracker/tracker_math.h"

namespace puppet::rt::tracker {
namespace {

// One sample's place in the image and its probe scale. The place is in q16 with the
// rounding half already added: col + floor((o s + 2^15) / 2^16) is floor((o s + col_q16) /
// 2^16) exactly, as col 2^16 is a whole multiple, one addition less per coordinate.
struct Pixel {
  int32_t col_q16, row_q16;  // col * 2^16 + 2^15, row * 2^16 + 2^15
  int32_t scale_q16;         // probe_scale_q16 at its depth
};

// The person's depth image by rows: a probe's pixel is rows[row][col], one load to find the
// row rather than a multiplication (the walk's probes are most of the forest's work).
using Rows = const uint16_t* const*;

// The depth a probe reads: the person's depth at p + o * scale (rounded), probe_far outside.
inline int32_t probe(Rows rows, uint16_t far, const Pixel& p, const int16_t o[2]) {
  // |o| <= 4000 and scale <= 327680: |o s| <= 1.32e9, and with the place below 2.1e7 the
  // sums stay inside int32; in the target's own word they index the image with no widening.
  const ptrdiff_t c = ptrdiff_t{o[0]} * p.scale_q16 + p.col_q16;
  const ptrdiff_t r = ptrdiff_t{o[1]} * p.scale_q16 + p.row_q16;
  // A non-negative place shifted is its floor; a negative one is off the image, and as an
  // unsigned word it shifts to 2^15 or more, past the width and height: one unsigned test
  // each, no shift of a negative number.
  const size_t col = static_cast<size_t>(c) >> 16, row = static_cast<size_t>(r) >> 16;
  if ((col >= kWidth) | (row >= kHeight)) return far;
  return rows[row][col];
}

// The leaf the sample reaches in one tree. The opened file's trees are in preorder with
// every `next` inside its subtree, so the walk ends at a leaf within tree_depth steps.
const TreeLeaf& walk(const TrackerView& f, const TreeEntry& tree, Rows depth, const Pixel& p) {
  const TreeNode* nodes = f.nodes + tree.first_node;
  const uint16_t far = f.settings->probe_far_mm;
  const TreeNode* n = nodes;
  while (!(n->flags & kNodeLeaf)) {
    const int32_t feature = probe(depth, far, p, n->u) - probe(depth, far, p, n->v);
    n = feature < n->threshold_mm ? n + 1 : nodes + n->next;
  }
  return f.leaves[tree.first_leaf + n->next];
}

// The part with the largest summed share over the leaves reached, the lowest on a tie.
uint8_t part_of(const TreeLeaf* const* reached, uint32_t trees) {
  uint8_t best = 0;
  uint32_t best_sum = 0;
  for (uint32_t t = 0; t < trees; ++t) {
    const uint8_t part = reached[t]->part;
    uint32_t sum = 0;
    for (uint32_t u = 0; u < trees; ++u) {
      if (reached[u]->part == part) sum += reached[u]->part_q8;
    }
    if (sum > best_sum || (sum == best_sum && part < best)) best = part, best_sum = sum;
  }
  return best;
}

// A joint's list when full and another vote is to be kept: every second kept vote dropped
// (votes.h). Whether the arrival is still kept is the caller's test, with the new mask.
void thin(Vote* buffer, VoteList& list) {
  const uint32_t kept = (list.count + 1) >> 1;
  for (uint32_t i = 1; i < kept; ++i) buffer[i] = buffer[2 * i];
  list.count = kept;
  list.keep_mask = 2 * list.keep_mask + 1;
}

// The leaf's votes to their joints' lists, each made only when its list keeps it.
void cast_votes(const ForestJob& j, const TreeLeaf& leaf, const Vec3Mm& surface, uint32_t area) {
  const JointVote* votes = j.file->votes + leaf.first_vote;
  VoteList* lists = j.lists.data;
  Vote* all = j.votes.data;
  const uint32_t capacity = j.capacity;
  for (uint32_t k = 0; k < leaf.vote_count; ++k) {
    const JointVote& jv = votes[k];
    VoteList& list = lists[jv.joint];
    const uint32_t arrival = list.seen++;
    if (arrival & list.keep_mask) continue;
    Vote* buffer = all + jv.joint * capacity;
    if (list.count == capacity) {
      thin(buffer, list);
      if (arrival & list.keep_mask) continue;
    }
    // Surface points lie within 25.6 m and offsets within 4 m (the settings' and the votes'
    // checks): each sum fits int16.
    buffer[list.count++] = {static_cast<int16_t>(surface.x + jv.offset_mm[0]),
                            static_cast<int16_t>(surface.y + jv.offset_mm[1]),
                            static_cast<int16_t>(surface.z + jv.offset_mm[2]), 0,
                            jv.weight_q8 * area};
  }
}

}  // namespace

bool ForestJob::Validate() const {
  if (!file || !file->settings || !person_depth.data ||
      person_depth.size < uint32_t{kWidth} * kHeight || !samples.usable() || !parts.data ||
      parts.size < samples.size || !votes.data || capacity == 0 ||
      votes.size < uint64_t{kJointCount} * capacity || !lists.data || lists.size < kJointCount) {
    return false;
  }
  for (size_t i = 0; i < samples.size; ++i) {
    if (samples[i] >= uint32_t{kWidth} * kHeight) return false;
    const uint16_t z = person_depth[samples[i]];
    if (z < file->settings->min_depth_mm || z > file->settings->max_depth_mm) return false;
  }
  return true;
}

bool ForestJob::Run() const {
  if (!Validate()) return false;
  for (uint32_t joint = 0; joint < kJointCount; ++joint) lists[joint] = VoteList{};
  const TrackerSettings& s = *file->settings;
  const Camera camera = {s.focal_q16, s.center_x_q16, s.center_y_q16};
  const TreeLeaf* reached[kMaxTrees];
  const uint16_t* rows[kHeight];
  for (uint32_t row = 0; row < kHeight; ++row) rows[row] = person_depth.data + row * kWidth;
  for (size_t k = 0; k < samples.size; ++k) {
    const uint32_t index = samples[k];
    const int32_t row = static_cast<int32_t>(pixel_row(index));
    const int32_t col = static_cast<int32_t>(index) - row * kWidth;
    const uint32_t z = person_depth[index];
    const Pixel p = {col * 65536 + 32768, row * 65536 + 32768, probe_scale_q16(camera, z)};
    for (uint32_t t = 0; t < file->tree_count; ++t) {
      reached[t] = &walk(*file, file->trees[t], rows, p);
    }
    parts[k] = part_of(reached, file->tree_count);
    const Vec3Mm surface = surface_point(camera, col, row, static_cast<int32_t>(z));
    const uint32_t area = (z * z + 8192) >> 14;
    for (uint32_t t = 0; t < file->tree_count; ++t) cast_votes(*this, *reached[t], surface, area);
  }
  return true;
}

}  // namespace puppet::rt::tracker
