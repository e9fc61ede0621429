#include "instance/driver_joints.h"

#include "jobs/user_angles_job.h"
#include "jobs/user_torso.h"

namespace puppet::rt {
namespace {

constexpr uint32_t kTorsoJoints = (1u << kUserShoulderCenter) | (1u << kUserShoulderLeft) |
                                  (1u << kUserShoulderRight) | (1u << kUserHipLeft) |
                                  (1u << kUserHipRight);

// The joints the bone ending at `joint` is read from: its ends, and the bones above it
// until one hangs from the trunk (records come parents first, joint i + 1 at record i).
uint32_t bone_joints(const model::ModelView& model, uint32_t joint) {
  uint32_t mask = kTorsoJoints;
  // At most 19 steps: each parent is lower than its child (the loader checked).
  while (joint >= 1 && joint < kUserJointCount) {
    const UserBoneRecord& bone = model.user_bones[joint - 1];
    mask |= (1u << bone.joint) | (1u << bone.parent);
    if ((bone.flags & kUserBoneTorsoParent) != 0) break;
    joint = bone.parent;
  }
  return mask;
}

}  // namespace

uint32_t user_channel_joints(const model::ModelView& model, uint32_t channel) {
  if (channel < 3) return kTorsoJoints;  // the root's lean and heading: the torso frame
  for (uint32_t joint = 1; joint < kUserJointCount; ++joint) {
    if (channel < user_bone_first_channel(joint) + 3) return bone_joints(model, joint);
  }
  return kTorsoJoints;
}

void find_driver_joints(const model::ModelView& model, uint32_t* out) {
  for (uint32_t j = 0; j < model.joint_count; ++j) out[j] = 0;
  for (size_t i = 0; i < model.regression.size; ++i) {
    const RegressionChannelRecord& r = model.regression[i];
    out[r.joint] |= user_channel_joints(model, r.user_channel);
  }
}

}  // namespace puppet::rt
