#include "jobs/regression_job.h"

namespace puppet::rt {

bool RegressionJob::Validate() const {
  if (!user_channels.usable() || !channels.usable() || !joints.usable()) return false;
  for (size_t i = 0; i < channels.size; ++i) {
    const RegressionChannelRecord& r = channels[i];
    if (!regression_record_valid(r) || r.joint >= joints.size || r.axis > 2 ||
        r.user_channel >= user_channels.size) {
      return false;
    }
  }
  return true;
}

bool RegressionJob::Run() const {
  if (!Validate()) return false;
  for (size_t j = 0; j < joints.size; ++j) joints[j] = {0, 0, 0};  // unfitted: rest
  for (size_t i = 0; i < channels.size; ++i) {
    const RegressionChannelRecord& r = channels[i];
    const angle_q28_t value = evaluate_regression(r, user_channels[r.user_channel]);
    RotVecQ28& out = joints[r.joint];
    (r.axis == 0 ? out.x : r.axis == 1 ? out.y : out.z) = value;
  }
  return true;
}

}  // namespace puppet::rt
