#include "jobs/blend_job.h"

#include "fixed/quat.h"
#include "jobs/positions.h"

namespace puppet::rt {

bool BlendJob::Validate() const {
  if (!from.usable() || !to.usable() || !rotations.usable() || !from_translations.usable() ||
      !to_translations.usable() || !translations.usable()) {
    return false;
  }
  return from.size == to.size && rotations.size == from.size &&
         from_translations.size == to_translations.size &&
         translations.size == from_translations.size && weight <= kWeightOne;
}

bool BlendJob::Run() const {
  if (!Validate()) return false;
  const q30_t t = weight_to_q30(weight);
  for (size_t j = 0; j < rotations.size; ++j) {
    rotations[j] = weight == 0            ? from[j]
                   : weight == kWeightOne ? to[j]
                                          : quat_nlerp(from[j], to[j], t);
  }
  for (size_t j = 0; j < translations.size; ++j) {
    translations[j] = lerp_mm(from_translations[j], to_translations[j], t);
  }
  return true;
}

}  // namespace puppet::rt
