// How far the user drives each character joint this frame. A joint's trust rises by
// ease_step per frame (to 1.0) while the user is there and every user joint its regression
// reads is tracked, and falls by ease_step (to 0) otherwise: an untracked or inferred joint,
// an impossible value or a user who leaves fades the regression out over ease_frames, and
// back in when the joints return. The synthesis weight is the model's weight times trust,
// so a joint without trust shows its base pose (the clip, or rest).
#pragma once

#include <stdint.h>

#include "jobs/span.h"
#include "jobs/synthesis_job.h"
#include "model/model_view.h"

namespace puppet::rt {

// 1.0 / ease_frames in weight q15, rounded up so ease_frames steps always reach the end
// (ease_frames 0: at once).
weight_q15_t ease_step(uint32_t ease_frames);

// trust[j] one frame on; weights[j] = model weight * trust (rounded). `tracked` has bit u set
// for each tracked user joint (0 when nobody is there). Returns the largest weight given.
weight_q15_t update_user_drive(const model::ModelView& model, const uint32_t* driver_joints,
                               uint32_t tracked, bool present, weight_q15_t step,
                               weight_q15_t* trust, SynthesisJointRecord* weights);

}  // namespace puppet::rt
