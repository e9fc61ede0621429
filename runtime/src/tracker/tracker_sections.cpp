#include "tracker/tracker_sections.h"

#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

// Far above any real forest (3 trees of depth 20 have at most 6 M nodes, and the file stops
// at 16 MiB): the limits only keep every count * size inside uint32.
constexpr uint32_t kMaxRecords = 1u << 24;

constexpr container::SectionSpec kSpecs[] = {
    {kSectionSettings, "settings", sizeof(TrackerSettings), 1},
    {kSectionJoints, "joints", sizeof(TrackerJoint), kJointCount},
    {kSectionTrees, "trees", sizeof(TreeEntry), kMaxTrees},
    {kSectionNodes, "nodes", sizeof(TreeNode), kMaxRecords},
    {kSectionLeaves, "leaves", sizeof(TreeLeaf), kMaxRecords},
    {kSectionVotes, "votes", sizeof(JointVote), kMaxRecords},
    {kSectionDepthTable, "depth table", sizeof(uint16_t), kRawValues},
};

constexpr container::ContainerFormat kTrackerContainer = {
    kMagic,       "PUPPETTK",   "tracker",
    kFormatMajor, kFormatMinor, kMaxFileBytes,
    kMaxSections, kSpecs,       sizeof kSpecs / sizeof kSpecs[0]};

}  // namespace

const container::ContainerFormat& tracker_container() {
  return kTrackerContainer;
}

}  // namespace puppet::rt::tracker
