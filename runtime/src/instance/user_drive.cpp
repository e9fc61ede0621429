#include "instance/user_drive.h"

#include "fixed/reciprocal.h"

namespace puppet::rt {
namespace {

// HipCenter, Spine, ShoulderCenter and the hips (Kinect v1 joints 0, 1, 2, 12, 16): trusted
// when tracked or inferred. Trackers infer them more often than not (docs/runtime/api.md,
// "Trust"), and the torso frame they give is sound either way.
constexpr uint32_t kSeenEnoughJoints = 0x7u | (1u << 12) | (1u << 16);

}  // namespace

weight_q15_t ease_step(uint32_t ease_frames) {
  if (ease_frames <= 1) return kWeightOne;
  const uint32_t step = divide_floor(uint64_t{kWeightOne} + ease_frames - 1, ease_frames);
  return static_cast<weight_q15_t>(step);
}

weight_q15_t update_user_drive(const model::ModelView& model, const uint32_t* driver_joints,
                               uint32_t tracked, uint32_t seen, bool present, weight_q15_t step,
                               weight_q15_t* trust, SynthesisJointRecord* weights) {
  weight_q15_t largest = 0;
  for (uint32_t j = 0; j < model.joint_count; ++j) {
    const uint32_t reads = driver_joints[j];
    const bool driven = present && reads != 0 && (reads & ~kSeenEnoughJoints & ~tracked) == 0 &&
                        (reads & kSeenEnoughJoints & ~seen) == 0;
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
