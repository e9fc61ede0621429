// The tracker file's fixed layout: header, section table (the same container as the puppet
// model's, with its own magic and versions), section ids and records. models/TRACKER-FORMAT.md
// is the specification; this header is its code and must say the same.
//
// Every struct is read in place from the file's bytes (they may sit in flash): fixed-width
// fields at their natural alignment, no padding the compiler could add; the static_asserts
// pin every size.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace puppet::rt::tracker {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the tracker file is little-endian and read in place");

// "PUPPETTK".
constexpr uint8_t kMagic[8] = {'P', 'U', 'P', 'P', 'E', 'T', 'T', 'K'};
constexpr uint16_t kFormatMajor = 1;
constexpr uint16_t kFormatMinor = 2;  // 1.1: joint flags; 1.2: kJointWithinReach

constexpr uint32_t kMaxFileBytes = 1u << 24;  // 16 MiB (the goal is 8 MB)
constexpr uint16_t kMaxSections = 16;

constexpr uint16_t kWidth = 320;  // the working image
constexpr uint16_t kHeight = 240;
constexpr uint16_t kJointCount = 20;  // Kinect v1, NUI_SKELETON_POSITION_INDEX order
constexpr uint16_t kMaxParts = 32;
constexpr uint16_t kMaxTrees = 8;
constexpr uint16_t kMaxTreeDepth = 32;
constexpr int16_t kMaxProbeMm = 4000;  // |u|, |v| of a node: keeps u * scale inside int32
constexpr uint16_t kRawValues = 2048;  // the depth table's entries

enum SectionId : uint32_t {
  kSectionSettings = 1,    // one TrackerSettings
  kSectionJoints = 2,      // 20 TrackerJoint
  kSectionTrees = 3,       // TreeEntry per tree
  kSectionNodes = 4,       // TreeNode, the trees' nodes back to back in tree order
  kSectionLeaves = 5,      // TreeLeaf, the trees' leaves back to back in tree order
  kSectionVotes = 6,       // JointVote, the leaves' votes back to back in leaf order
  kSectionDepthTable = 7,  // 2048 u16: raw 11-bit value -> mm (0 = no reading; raw 2047 is 0,
                           // and the nonzero entries never decrease)
};

// kSectionSettings: one record, 64 bytes.
struct TrackerSettings {
  uint16_t width, height;  // 320, 240
  uint16_t part_count;     // P, 1..32
  uint16_t joint_count;    // 20
  int32_t focal_q16;       // focal length in working pixels, * 2^16 (SDK nominal 285.63)
  int32_t center_x_q16;    // principal point, working pixels * 2^16
  int32_t center_y_q16;
  uint16_t min_depth_mm;   // readings nearer than this are no reading (>= 400)
  uint16_t max_depth_mm;   // ... and farther than this (<= 8000)
  uint16_t probe_far_mm;   // what a probe off the person or off the image reads (> max_depth_mm)
  uint16_t sample_pixels;  // the most person pixels the forest evaluates per frame, 1..16384
  // Foreground and person.
  uint16_t background_frames;     // frames over which the background is learned, 1..600
  uint16_t background_margin_mm;  // nearer than the background by more: foreground
  uint16_t floor_margin_mm;       // within this of the floor plane: floor, not foreground
  uint16_t min_person_pixels;     // a smaller component is not a person (working pixels)
  uint16_t join_depth_mm;         // neighbours nearer in depth are one component
  uint16_t lost_frames;           // frames without the person before user_present goes 0
  // Votes and joints.
  uint16_t vote_capacity;          // votes kept per joint and frame, 16..4096
  uint16_t mean_shift_iterations;  // 1..32
  uint16_t tracked_q15;            // vote confidence at or above which a joint is tracked
  uint16_t inferred_q15;           // ... inferred (below: not tracked); <= tracked_q15
  uint16_t smoothing_q15;          // the temporal filter's weight of a new measurement
  uint16_t bone_tolerance_q15;     // relative deviation from a measured bone length accepted
  uint16_t max_tree_depth;         // no root-to-leaf path is longer (nodes), 1..32
  uint16_t flags;                  // none defined: 0
  uint32_t reserved[2];            // 0
};
static_assert(sizeof(TrackerSettings) == 64, "tracker settings layout");

// kSectionJoints: one record per Kinect v1 joint, in joint order, 16 bytes.
//
// kJointSidesByChain: the joint and its mirror are placed together from both joints' votes
// (the densest mode of the two lists, then the densest of the votes farther than twice the
// bandwidth from it), and which of the two modes is which side is decided by their parents
// (mean_shift_job.h). Set on both joints of a pair or on neither; not on a midline joint nor
// on one whose parent is midline (its parent would not tell the sides); the two bandwidths
// equal. Two legs look alike to the forest, which often puts a pixel of one on the other,
// while the offset it votes to the nearest knee is right.
constexpr uint16_t kJointSidesByChain = 1u << 0;
// kJointWithinReach (format 1.2): the joint's mode is sought only among its votes within
// bone_max_mm + bandwidth_mm of its parent as placed this frame (when the parent has votes).
// A raised wrist's few votes would otherwise lose to those of the pixels that, in training,
// lay beside a hanging hand (a thigh's) and go on voting for one; the elbow they hang from
// is placed well. Not on HipCenter, nor with kJointSidesByChain.
constexpr uint16_t kJointWithinReach = 1u << 1;
struct TrackerJoint {
  int16_t parent;         // the Kinect v1 tree: -1 for HipCenter, else the parent joint
  int16_t mirror;         // the left/right counterpart (a midline joint: itself)
  uint16_t bandwidth_mm;  // mean shift's kernel radius for this joint's votes, 10..1000
  uint16_t bone_min_mm;   // the bone from the parent is plausible within [min, max]
  uint16_t bone_max_mm;   // (HipCenter: both 0)
  uint16_t max_step_mm;   // a move longer than this in one frame is an outlier
  uint16_t flags;         // kJoint* bits; the others 0
  uint16_t reserved;      // 0
};
static_assert(sizeof(TrackerJoint) == 16, "tracker joint layout");

// kSectionTrees: where each tree's nodes and leaves are. Trees are back to back in table
// order: tree 0's nodes start at node 0, each next tree's where the previous one's end;
// the same for leaves.
struct TreeEntry {
  uint32_t first_node;
  uint32_t node_count;  // >= 1; node 0 of a tree (first_node) is its root
  uint32_t first_leaf;
  uint32_t leaf_count;  // >= 1
};
static_assert(sizeof(TreeEntry) == 16, "tree entry layout");

// kSectionNodes: 16 bytes. A split node's left child is the next node (depth-first order);
// its right child is `next`, an index within the tree greater than its own. A leaf node's
// `next` is the index of its TreeLeaf within the tree, and its u, v and threshold are 0.
// Each tree's nodes are the tree in preorder: the subtree of node i is a run [i, e) of
// indices, and for a split its left subtree is [i + 1, next) and its right one [next, e),
// neither empty (so every node is reached from the root exactly once).
//
// The split at working pixel p (col, row) of depth z mm (a person pixel):
//   scale_q16 = (focal_q16 + z / 2) / z                       (integer division)
//   probe(o)  = (col + ((o[0] * scale_q16 + 32768) >> 16), row + ((o[1] * scale_q16 + 32768) >>
//   16)) D(q)      = the depth at q when q is inside the image and a person pixel, else
//   probe_far_mm f         = D(probe(u)) - D(probe(v)) f < threshold_mm: left, else right.
// u, v are millimetres in the plane of p (columns right, rows down), |u|, |v| <= 4000; the
// shift is arithmetic (floor).
constexpr uint16_t kNodeLeaf = 1u << 0;
struct TreeNode {
  int16_t u[2];
  int16_t v[2];
  int16_t threshold_mm;
  uint16_t flags;  // kNode* bits; the others 0
  uint32_t next;
};
static_assert(sizeof(TreeNode) == 16, "tree node layout");

// kSectionLeaves: 8 bytes. The votes of a leaf are votes [first_vote, first_vote + vote_count)
// of the votes section; leaves' votes are back to back in leaf order (leaf 0's at vote 0).
struct TreeLeaf {
  uint32_t first_vote;
  uint8_t vote_count;  // 0..20, at most one vote per joint
  uint8_t part;        // the most frequent part of the training pixels that reached it
  uint8_t part_q8;     // its share of them, 1..255 (/255)
  uint8_t reserved;    // 0
};
static_assert(sizeof(TreeLeaf) == 8, "tree leaf layout");

// kSectionVotes: 8 bytes. A pixel that reaches the leaf votes for `joint` at its surface
// point plus offset_mm (camera space: +X the sensor's left, +Y up, +Z away from the sensor),
// with weight weight_q8 (1..255). The surface point of working pixel (col, row), depth z:
//   x = round((col * 2^16 - center_x_q16) * z / focal_q16), y = round((center_y_q16 - row * 2^16) *
//   z / focal_q16)
struct JointVote {
  int16_t offset_mm[3];
  uint8_t joint;      // 0..19, increasing within a leaf
  uint8_t weight_q8;  // 1..255
};
static_assert(sizeof(JointVote) == 8, "joint vote layout");

}  // namespace puppet::rt::tracker
