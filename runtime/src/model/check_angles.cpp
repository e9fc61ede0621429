// The sections of step 2: the user bones the angle channels are read against, and the
// regression channels that turn them into character channels.
#include "jobs/regression_job.h"
#include "jobs/user_angles_job.h"
#include "model/opening.h"

namespace puppet::rt::model {

bool check_user_bones(Opening& o) {
  SectionBytes s;
  if (!o.require(kSectionUserBones, kUserBoneCount, &s)) return false;
  const UserBoneRecord* bones = reinterpret_cast<const UserBoneRecord*>(s.data);
  // The job's own Validate is the one definition of a well-formed record; a frame at the
  // origin and a scratch output make it check the records alone.
  const Vec3Mm origin[kUserJointCount] = {};
  angle_q28_t scratch[kUserChannelCount];
  UserAnglesJob job;
  job.positions = {origin, kUserJointCount};
  job.bones = {bones, kUserBoneCount};
  job.channels = {scratch, kUserChannelCount};
  if (!job.Validate()) {
    o.refuse_in(kSectionUserBones)
        .add(
            "a record's joint, parent, flags or reserved byte is not as "
            "the user skeleton has it");
    return false;
  }
  o.view.user_bones = bones;
  return true;
}

bool check_regression(Opening& o) {
  const SectionBytes s = o.section(kSectionRegression);
  const RegressionChannelRecord* records = reinterpret_cast<const RegressionChannelRecord*>(s.data);
  for (uint32_t i = 0; i < s.count; ++i) {
    const RegressionChannelRecord& r = records[i];
    if (!regression_record_valid(r)) {
      o.refuse_in(kSectionRegression)
          .add("channel ")
          .add(i)
          .add(": unknown form, a width B not above 0, or a field not 0");
      return false;
    }
    if (r.joint >= o.view.joint_count || r.axis >= 3 || r.user_channel >= kUserChannelCount) {
      o.refuse_in(kSectionRegression)
          .add("channel ")
          .add(i)
          .add(": joint ")
          .add(uint32_t{r.joint})
          .add(" of ")
          .add(o.view.joint_count)
          .add(", axis ")
          .add(uint32_t{r.axis})
          .add(", user channel ")
          .add(uint32_t{r.user_channel})
          .add(" of 60");
      return false;
    }
  }
  o.view.regression = {records, s.count};
  return true;
}

}  // namespace puppet::rt::model
