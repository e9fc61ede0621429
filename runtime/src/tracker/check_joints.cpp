// The joint records: the Kinect v1 tree, a mirror that pairs left with right and keeps the
// tree (the skeleton step swaps whole chains by it), sane bandwidths and bone bounds, and
// the flags (format 1.1) on pairs that can take them.
#include "tracker/kinect_skeleton.h"
#include "tracker/tracker_opening.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint16_t kMinBandwidthMm = 10, kMaxBandwidthMm = 1000;
constexpr uint16_t kMaxBoneMm = 2000;

bool bones_sane(uint32_t j, const TrackerJoint& r) {
  if (j == kHipCenter) return r.bone_min_mm == 0 && r.bone_max_mm == 0;
  return r.bone_min_mm >= 1 && r.bone_min_mm <= r.bone_max_mm && r.bone_max_mm <= kMaxBoneMm;
}

// kJointSidesByChain (tracker_format.h): the pair's two joints both flagged, with one
// bandwidth (their votes are searched together), off the midline and hanging from parents
// off it (the two parents must differ to tell the sides). Mirrors are checked before this.
bool sides_by_chain_sane(const TrackerJoint* joints, uint32_t j) {
  const TrackerJoint& r = joints[j];
  const TrackerJoint& m = joints[r.mirror];
  return r.mirror != static_cast<int32_t>(j) && (m.flags & kJointSidesByChain) &&
         m.bandwidth_mm == r.bandwidth_mm && r.parent >= 0 && joints[r.parent].mirror != r.parent;
}

}  // namespace

bool check_joints(Opening& o) {
  container::SectionBytes s;
  if (!o.require(kSectionJoints, kJointCount, &s)) return false;
  const TrackerJoint* joints = reinterpret_cast<const TrackerJoint*>(s.data);
  for (uint32_t j = 0; j < kJointCount; ++j) {
    const TrackerJoint& r = joints[j];
    Problem* p = nullptr;
    if (r.parent != kKinectParent[j]) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j).add(": parent ").add_signed(r.parent);
      p->add(", the Kinect v1 tree has ").add_signed(kKinectParent[j]);
    } else if (r.mirror < 0 || r.mirror >= kJointCount ||
               joints[r.mirror].mirror != static_cast<int32_t>(j)) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j).add(": mirror ").add_signed(r.mirror);
      p->add(" is not a joint whose mirror is ").add(j);
    } else if (j != kHipCenter && joints[r.parent].mirror != kKinectParent[r.mirror]) {
      // The mirror of a joint's parent is the parent of its mirror: chains map onto chains.
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j).add(": mirror ").add_signed(r.mirror);
      p->add(" does not hang from the mirror of its parent");
    } else if (j == kHipCenter && r.mirror != kHipCenter) {
      p = &o.refuse_in(kSectionJoints).add("joint 0: the root is its own mirror");
    } else if (r.bandwidth_mm < kMinBandwidthMm || r.bandwidth_mm > kMaxBandwidthMm) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j).add(": bandwidth ");
      p->add(uint32_t{r.bandwidth_mm}).add(" mm outside 10 to 1000");
    } else if (!bones_sane(j, r)) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j).add(": bone bounds ");
      p->add(uint32_t{r.bone_min_mm}).add(" to ").add(uint32_t{r.bone_max_mm});
      p->add(" mm are not 1 <= min <= max <= 2000 (HipCenter: 0 and 0)");
    } else if (r.max_step_mm == 0 || r.reserved != 0 ||
               (r.flags & ~(kJointSidesByChain | kJointWithinReach)) != 0) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j);
      p->add(": max_step_mm 0, an unknown flag or a reserved field not 0");
    } else if (r.flags != 0 && o.view.file.header->version_minor < 1) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j);
      p->add(": joint flags are format 1.1, the file says 1.0");
    } else if ((r.flags & kJointWithinReach) && o.view.file.header->version_minor < 2) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j);
      p->add(": the within-reach flag is format 1.2, the file says 1.");
      p->add(uint32_t{o.view.file.header->version_minor});
    } else if ((r.flags & kJointWithinReach) &&
               (j == kHipCenter || (r.flags & kJointSidesByChain))) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j);
      p->add(": the within-reach flag needs a parent and no sides by chain");
    } else if ((r.flags & kJointSidesByChain) && !sides_by_chain_sane(joints, j)) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j);
      p->add(
          ": sides by chain needs a mirror with the flag and the same bandwidth, and a "
          "parent off the midline");
    }
    if (p) return false;
  }
  o.view.joints = joints;
  return true;
}

}  // namespace puppet::rt::tracker
