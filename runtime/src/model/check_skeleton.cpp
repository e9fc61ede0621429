// The character's skeleton: parents before children, names, flags, unit rest rotations.
#include "model/opening.h"

namespace puppet::rt::model {
namespace {

// A stored rest rotation is a unit quaternion rounded to q30: each component within 1/2
// LSB, so |q|^2 within about 2^32 of 2^60. 2^40 (a relative 1e-6) leaves room and still
// refuses anything that is not a rotation.
constexpr uint64_t kUnitTolerance = uint64_t{1} << 40;

bool unit_q30(const QuatQ30& q) {
  const int32_t c[4] = {q.w, q.x, q.y, q.z};
  uint64_t sum = 0;
  for (int32_t v : c) {
    if (v > kQ30One || v < -kQ30One) return false;
    sum += static_cast<uint64_t>(int64_t{v} * v);  // at most 2^60 each: the sum stays below 2^62
  }
  const uint64_t one = uint64_t{1} << 60;
  return sum + kUnitTolerance >= one && sum <= one + kUnitTolerance;
}

}  // namespace

bool check_skeleton(Opening& o) {
  const uint32_t n = o.view.settings->character_joints;
  SectionBytes s, r;
  if (!o.require(kSectionSkeleton, n, &s) || !o.require(kSectionRestRotations, n, &r)) return false;
  const SkeletonJoint* joints = reinterpret_cast<const SkeletonJoint*>(s.data);
  const QuatQ30* rest = reinterpret_cast<const QuatQ30*>(r.data);
  for (uint32_t j = 0; j < n; ++j) {
    const SkeletonJoint& joint = joints[j];
    if (joint.parent < -1 || joint.parent >= static_cast<int32_t>(j)) {
      o.refuse_in(kSectionSkeleton)
          .add("joint ")
          .add(j)
          .add(": parent ")
          .add_signed(joint.parent)
          .add(" is not -1 or lower than ")
          .add(j);
      return false;
    }
    if (!o.check_record(kSectionSkeleton, "joint", j, joint.name, joint.flags, kJointEndSite,
                        joint.reserved)) {
      return false;
    }
    if (!unit_q30(rest[j])) {
      o.refuse_in(kSectionRestRotations).add("joint ").add(j).add(": not a unit quaternion");
      return false;
    }
  }
  o.view.joints = joints;
  o.view.joint_count = n;
  o.view.rest = {rest, n};
  return true;
}

}  // namespace puppet::rt::model
