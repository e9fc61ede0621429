// How far the user drives each character joint this frame. A joint's trust rises by
// ease_step per frame (to 1.0) while the user is there and every user joint its regression
// reads can be trusted, and falls by ease_step (to 0) otherwise: an untracked or inferred
// joint, an impossible value or a user who leaves fades the regression out over
// ease_frames, and back in when the joints return.
//
// Trusted means tracked, except for the three trunk joints (HipCenter, Spine,
// ShoulderCenter): the tracker infers them from the tracked hips and shoulders around them
// nearly always (ShoulderCenter in 94 % of the frames of an MSR Action3D wave, HipCenter
// sitting behind the hips), so demanding them tracked would switch every regression off;
// they count when tracked or inferred. The hips and shoulders that fix the torso frame must
// be tracked. The synthesis weight is the model's weight times trust,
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

// trust[j] one frame on; weights[j] = model weight * trust (rounded). `tracked` and `seen`
// have bit u set for each tracked (and each tracked or inferred) user joint. Returns the
// largest weight given.
weight_q15_t update_user_drive(const model::ModelView& model, const uint32_t* driver_joints,
                               uint32_t tracked, uint32_t seen, bool present, weight_q15_t step,
                               weight_q15_t* trust, SynthesisJointRecord* weights);

}  // namespace puppet::rt
