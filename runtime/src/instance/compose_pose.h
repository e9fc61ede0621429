// A class's pose for this frame: its clip at its clock (the rest pose when it has none, or
// when there is no class), then the synthesis of the regression on top with this frame's
// weights and the joints the class owns.
#pragma once

#include "instance/instance.h"

namespace puppet::rt {

// Writes pose->rotations and pose->root_mm. `weights` may be the model's records or this
// frame's (trust applied).
void compose_class_pose(const puppet_instance& instance, Span<const SynthesisJointRecord> weights,
                        ClassPose* pose);

// The root translation of the rest pose: joint 0's rest offset, rounded to mm.
Vec3Mm rest_root_mm(const model::ModelView& model);

// The cross-fade after a class change (step.cpp): it runs while the class fading out has
// frames to go (fade_frame < crossfade_frames). In the fade's k-th frame (fade_frame = k once
// composed) the class in force weighs k / crossfade_frames against it, in q15 rounded down,
// so after a step fade_weight is what that step's blend gave it: puppet_trace reports it.
// fade_weight needs crossfade_frames > 0, as every fade has.
bool fading(const puppet_instance& instance);
weight_q15_t fade_weight(const puppet_instance& instance);

}  // namespace puppet::rt
