#include "instance/user_drive.h"

#include "fixed/reciprocal.h"

namespace puppet::rt {

weight_q15_t ease_step(uint32_t ease_frames) {
  if (ease_frames <= 1) return kWeightOne;
  const uint32_t step = divide_floor(uint64_t{kWeightOne} + ease_frames - 1, ease_frames);
  return static_cast<weight_q15_t>(step);
}

weight_q15_t update_user_drive(const model::ModelView& model, const uint32_t* driver_joints,
                               uint32_t tracked, bool present, weight_q15_t step,
                               weight_q15_t* trust, SynthesisJointRecord* weights) {
  weight_q15_t largest = 0;
  for (uint32_t j = 0; j < model.joint_count; ++j) {
    const bool driven = present && driver_joints[j] != 0 && (driver_joints[j] & ~tracked) == 0;
    uint32_t t = trust[j];
    t = driven ? (t + step > kWeightOne ? kWeightOne : t + step) : (t > step ? t - step : 0);
    trust[j] = static_cast<weight_q15_t>(t);
    SynthesisJointRecord w = model.synthesis[j];
    // Both at most 2^15: the product fits, and the rounded result stays at most 2^15.
    w.weight = static_cast<weight_q15_t>((uint32_t{w.weight} * t + (1u << 14)) >> 15);
    weights[j] = w;
    if (w.weight > largest) largest = w.weight;
  }
  return largest;
}

}  // namespace puppet::rt
