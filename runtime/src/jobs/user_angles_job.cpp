#include "jobs/user_angles_job.h"

#include "fixed/bits.h"
#include "fixed/quat.h"
#include "fixed/rotate.h"
#include "fixed/rotvec.h"
#include "fixed/swing.h"
#include "fixed/vec3.h"
#include "jobs/positions.h"
#include "jobs/user_torso.h"

namespace puppet::rt {

namespace {

// v . axis in angle_q28_t for the axis in q30: the q30 dot product's one rounding of the
// exact sum, shifted by 30, leaves v's format (Q28 * Q30 / 2^30 = Q28).
angle_q28_t project(RotVecQ28 v, Vec3Q30 axis) {
  return dot_q30({v.x, v.y, v.z}, axis);
}

// pi * a: the swing of a bone exactly against its reference (docs/fit.md).
RotVecQ28 half_turn_about(Vec3Q30 a) {
  return {static_cast<angle_q28_t>(shift_right_round(int64_t{kPiQ28} * a.x, 30)),
          static_cast<angle_q28_t>(shift_right_round(int64_t{kPiQ28} * a.y, 30)),
          static_cast<angle_q28_t>(shift_right_round(int64_t{kPiQ28} * a.z, 30))};
}

}  // namespace

bool UserAnglesJob::Validate() const {
  if (!positions.usable() || !bones.usable() || !channels.usable()) return false;
  if (positions.size != kUserJointCount || bones.size != kUserBoneCount ||
      channels.size < kUserChannelCount) {
    return false;
  }
  for (size_t j = 0; j < positions.size; ++j) {
    if (!within_mm(positions[j], kUserMaxCoordinateMm)) return false;
  }
  for (size_t i = 0; i < bones.size; ++i) {
    const UserBoneRecord& bone = bones[i];
    if (bone.joint != i + 1 || bone.parent >= bone.joint || bone.reserved != 0) return false;
    if ((bone.flags & ~kUserBoneTorsoParent) != 0) return false;
    // HipCenter ends no bone, so it has no segment frame to read a child in.
    if ((bone.flags & kUserBoneTorsoParent) == 0 && bone.parent == 0) return false;
  }
  return true;
}

uint32_t user_bones_computed(Span<const UserBoneRecord> bones, uint32_t wanted) {
  uint32_t computed = wanted & kEveryUserBone;
  // Children come after their parents, so walking back carries each need up the chain.
  for (size_t i = bones.size; i-- > 0;) {
    const UserBoneRecord& bone = bones[i];
    const bool needed = (computed >> bone.joint) & 1u;
    if (needed && (bone.flags & kUserBoneTorsoParent) == 0) computed |= uint32_t{1} << bone.parent;
  }
  return computed;
}

bool UserAnglesJob::Run() const {
  if (!Validate()) return false;
  const uint32_t computed = user_bones_computed(bones, wanted_bones);
  const Vec3Mm* p = positions.data;
  const TorsoFrameQ30 torso = user_torso_frame(p);
  user_root_channels(torso, channels.data);
  // segment[j]: the turn from the torso frame to the frame of the segment ending at joint j
  // (the frame its bone was read in, carried by the bone's swing). Records come parents
  // first, so a parent's entry is set before its children read it.
  QuatQ30 segment[kUserJointCount];
  for (QuatQ30& q : segment) q = kQuatIdentity;
  for (size_t i = 0; i < bones.size; ++i) {
    const UserBoneRecord& bone = bones[i];
    angle_q28_t* out = channels.data + user_bone_first_channel(bone.joint);
    if (((computed >> bone.joint) & 1u) == 0) {
      out[0] = out[1] = out[2] = 0;
      continue;
    }
    const bool in_torso = (bone.flags & kUserBoneTorsoParent) != 0;
    const QuatQ30 in = in_torso ? kQuatIdentity : segment[bone.parent];
    const Vec3Mm from = p[bone.parent], to = p[bone.joint];
    // Coordinates within 2^24 keep the difference within int32.
    const UnitVec3 along = normalize_mm({to.x - from.x, to.y - from.y, to.z - from.z});
    RotVecQ28 v = {0, 0, 0};  // a bone of length 0 reads its reference
    if (along.valid) {
      // The bone's direction in torso coordinates (l, u, f), then in the segment frame.
      Vec3Q30 d = {dot_q30(torso.l, along.v), dot_q30(torso.u, along.v), dot_q30(torso.f, along.v)};
      if (!in_torso) d = quat_rotate_q30(quat_conjugate(in), d);
      const Swing swing = swing_rotvec(bone.r, d);
      v = swing.axis_defined ? swing.rotvec : half_turn_about(bone.a);
    }
    const bool still = v.x == 0 && v.y == 0 && v.z == 0;
    segment[bone.joint] = still ? in : quat_normalize(quat_multiply(in, quat_from_rotvec(v))).q;
    out[0] = project(v, bone.a);
    out[1] = project(v, bone.b);
    out[2] = static_cast<angle_q28_t>(norm3_rounded(v.x, v.y, v.z));
  }
  return true;
}

}  // namespace puppet::rt
