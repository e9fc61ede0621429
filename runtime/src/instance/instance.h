// An instance: a validated model view and the per-frame state, all inside the caller's
// workspace (workspace_layout.h). The C API (api.cpp) hands out pointers to it as the opaque
// puppet_instance; nothing outside the runtime sees this layout.
#pragma once

#include <stdint.h>

#include "fixed/types.h"
#include "instance/clip_clock.h"
#include "instance/user_input.h"
#include "instance/workspace_layout.h"
#include "jobs/classify_job.h"
#include "jobs/features_job.h"
#include "jobs/span.h"
#include "jobs/switch_job.h"
#include "jobs/synthesis_job.h"
#include "jobs/user_angles_job.h"
#include "model/model_view.h"
#include "puppet/puppet.h"

// "PUPI": set by init, so a pointer to anything else is refused.
constexpr uint32_t kInstanceTag = 0x49505550u;

// A class's pose in the making: its clip's clock, rotations and root translation.
struct ClassPose {
  int32_t class_index;  // -1: none (the rest pose)
  puppet::rt::ClipClock clock;
  puppet::rt::QuatQ30* rotations;  // [joints], in the workspace
  puppet::rt::Vec3Mm root_mm;
};

struct puppet_instance {
  uint32_t tag;
  puppet::rt::model::ModelView model;
  puppet::rt::WorkspaceLayout layout;
  puppet::rt::weight_q15_t ease_step;  // trust gained or lost per frame (1.0 = 32768)

  // Made at init from the model, constant afterwards.
  uint32_t* driver_joints;  // [joints]: bit u set when a regression of the joint reads user joint u
  uint32_t wanted_bones;    // the user bones whose channels the regressions read (UserAnglesJob)

  // Per-frame state (reset_state sets it).
  puppet::rt::UserInput input;
  // The classifier's (null without one): features of the frame as the user performs it.
  puppet::rt::FeatureState* feature_state;
  puppet::rt::FeatureSample* history;  // [samples]
  puppet::rt::q24_t* features;         // [kFeatureCount]
  int32_t* decision_values;            // [class pairs], the last frame with a body
  int32_t* scaled;                     // scratch: [scaled_dims]
  int32_t* svm_input;                  // scratch: [dims]
  int32_t* kernel;                     // scratch: [support vectors]
  uint16_t* votes;                     // scratch: [model classes]
  puppet::rt::SwitchState switch_state;
  int32_t winner;  // this frame's winning class, -1 without a body
  puppet::rt::angle_q28_t user_channels[puppet::rt::kUserChannelCount];
  puppet::rt::RotVecQ28* regressed;           // [joints]
  puppet::rt::weight_q15_t* trust;            // [joints]: how far the user drives it now
  puppet::rt::SynthesisJointRecord* weights;  // [joints]: the model's weights times trust
  ClassPose current;                          // the class in force
  ClassPose fading;                           // the class fading out (a cross-fade)
  uint32_t fade_frame;                        // frames into the cross-fade
  puppet::rt::QuatQ30* output;                // [joints]: the last frame's output
  puppet::rt::Vec3Mm output_root_mm;
  uint32_t frames;  // stepped since init or reset
};

namespace puppet::rt {

// The instance at `pointer`, or nullptr when it is none (NULL, or not made by init).
puppet_instance* instance_from(puppet_instance* pointer);
const puppet_instance* instance_from(const puppet_instance* pointer);

// Points the model-sized arrays into `workspace` and fills what init derives from the model
// (the instance's model and layout are set).
void place_arrays(puppet_instance* instance, uint8_t* workspace);
// The state of a fresh instance: no user, the start class at the start of its clip, the
// output at that class's base pose.
void reset_state(puppet_instance* instance);

}  // namespace puppet::rt
