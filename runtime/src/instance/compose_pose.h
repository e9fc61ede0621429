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

}  // namespace puppet::rt
