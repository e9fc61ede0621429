// Which user joints a character joint's regression reads: the joints of its channels'
// bones (each bone's two ends and the bones above it up to the trunk) and the five joints of
// the torso frame, as docs/fit.md defines `user_channel_joints` for the trainer. A joint is
// driven by the user only while all of them can be trusted (user_drive.h).
#pragma once

#include <stdint.h>

#include "model/model_view.h"

namespace puppet::rt {

// Bit u set: user channel `channel` (the runtime's 60) reads Kinect v1 joint u.
uint32_t user_channel_joints(const model::ModelView& model, uint32_t channel);

// out[j] for every character joint j: the union over its regression records.
void find_driver_joints(const model::ModelView& model, uint32_t* out);

}  // namespace puppet::rt
