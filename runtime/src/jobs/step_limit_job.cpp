#include "jobs/step_limit_job.h"

#include "fixed/bits.h"
#include "fixed/quat.h"
#include "fixed/reciprocal.h"
#include "fixed/rotvec.h"
#include "fixed/vec3.h"
#include "jobs/positions.h"

namespace puppet::rt {

namespace {

// c * step / length, rounded, for |c| <= length and 0 <= step < length (so it fits).
int32_t shorten(int32_t c, uint32_t step, uint32_t length) {
  const uint32_t m = divide_rounded(uint64_t{magnitude32(c)} * step, length);
  return c < 0 ? -static_cast<int32_t>(m) : static_cast<int32_t>(m);
}

QuatQ30 limit_rotation(QuatQ30 previous, QuatQ30 target, angle_q28_t max_step) {
  const RotVecQ28 r = quat_to_rotvec(quat_multiply(quat_conjugate(previous), target));
  const uint32_t angle = norm3_rounded(r.x, r.y, r.z);
  const uint32_t step = static_cast<uint32_t>(max_step);
  if (angle <= step) return target;
  const RotVecQ28 part = {shorten(r.x, step, angle), shorten(r.y, step, angle),
                          shorten(r.z, step, angle)};
  return quat_normalize(quat_multiply(previous, quat_from_rotvec(part))).q;
}

Vec3Mm limit_translation(Vec3Mm previous, Vec3Mm target, mm_t max_step) {
  // Both within 2^30, so each difference fits int32.
  const Vec3Mm d = {target.x - previous.x, target.y - previous.y, target.z - previous.z};
  const uint32_t length = norm3_rounded(d.x, d.y, d.z);
  const uint32_t step = static_cast<uint32_t>(max_step);
  if (length <= step) return target;
  return {previous.x + shorten(d.x, step, length), previous.y + shorten(d.y, step, length),
          previous.z + shorten(d.z, step, length)};
}

}  // namespace

bool StepLimitJob::Validate() const {
  if (!previous.usable() || !target.usable() || !rotations.usable() ||
      !previous_translations.usable() || !target_translations.usable() || !translations.usable()) {
    return false;
  }
  if (previous.size != target.size || rotations.size != previous.size ||
      previous_translations.size != target_translations.size ||
      translations.size != previous_translations.size || max_step < 0 || max_step_mm < 0) {
    return false;
  }
  for (size_t j = 0; j < translations.size; ++j) {
    if (!within_mm(previous_translations[j], kStepLimitMaxCoordinateMm) ||
        !within_mm(target_translations[j], kStepLimitMaxCoordinateMm)) {
      return false;
    }
  }
  return true;
}

bool StepLimitJob::Run() const {
  if (!Validate()) return false;
  for (size_t j = 0; j < rotations.size; ++j) {
    rotations[j] = limit_rotation(previous[j], target[j], max_step);
  }
  for (size_t j = 0; j < translations.size; ++j) {
    translations[j] =
        limit_translation(previous_translations[j], target_translations[j], max_step_mm);
  }
  return true;
}

}  // namespace puppet::rt
