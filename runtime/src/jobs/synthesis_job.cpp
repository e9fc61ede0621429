#include "jobs/synthesis_job.h"

#include "fixed/quat.h"
#include "fixed/rotvec.h"

namespace puppet::rt {

namespace {

bool owned_by_class(Span<const uint32_t> mask, size_t joint) {
  return mask.size != 0 && ((mask[joint >> 5] >> (joint & 31u)) & 1u) != 0;
}

}  // namespace

bool SynthesisJob::Validate() const {
  if (!base.usable() || !rest.usable() || !regression.usable() || !joints.usable() ||
      !owned.usable() || !rotations.usable()) {
    return false;
  }
  const size_t n = joints.size;
  if (base.size != n || rest.size != n || regression.size != n || rotations.size != n) {
    return false;
  }
  if (owned.size != 0 && owned.size < ((n + 31) >> 5)) return false;
  for (size_t j = 0; j < n; ++j) {
    const SynthesisJointRecord& r = joints[j];
    if (r.weight > kWeightOne || (r.flags & ~kSynthesisLayered) != 0 || r.reserved != 0) {
      return false;
    }
  }
  return true;
}

bool SynthesisJob::Run() const {
  if (!Validate()) return false;
  for (size_t j = 0; j < joints.size; ++j) {
    const SynthesisJointRecord& r = joints[j];
    const QuatQ30 from = base[j];  // read before the write: rotations may alias base
    if (r.weight == 0 || owned_by_class(owned, j)) {
      rotations[j] = from;
      continue;
    }
    const QuatQ30 frame = (r.flags & kSynthesisLayered) != 0 ? from : rest[j];
    const QuatQ30 target = quat_multiply(frame, quat_from_rotvec(regression[j]));
    rotations[j] = quat_nlerp(from, target, weight_to_q30(r.weight));
  }
  return true;
}

}  // namespace puppet::rt
