// The joint records: the Kinect v1 tree, a mirror that pairs left with right and keeps the
// tree (the skeleton step swaps whole chains by it), sane bandwidths and bone bounds.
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
    } else if (r.max_step_mm == 0 || r.reserved != 0) {
      p = &o.refuse_in(kSectionJoints).add("joint ").add(j);
      p->add(": max_step_mm 0 or a reserved field not 0");
    }
    if (p) return false;
  }
  o.view.joints = joints;
  return true;
}

}  // namespace puppet::rt::tracker
