#include "instance/instance.h"

#include <string.h>

#include "instance/compose_pose.h"
#include "instance/driver_joints.h"
#include "instance/user_drive.h"

namespace puppet::rt {

puppet_instance* instance_from(puppet_instance* pointer) {
  return pointer && pointer->tag == kInstanceTag ? pointer : nullptr;
}

const puppet_instance* instance_from(const puppet_instance* pointer) {
  return pointer && pointer->tag == kInstanceTag ? pointer : nullptr;
}

void place_arrays(puppet_instance* instance, uint8_t* workspace) {
  const WorkspaceLayout& w = instance->layout;
  instance->driver_joints = reinterpret_cast<uint32_t*>(workspace + w.driver_joints);
  instance->regressed = reinterpret_cast<RotVecQ28*>(workspace + w.regressed);
  instance->trust = reinterpret_cast<weight_q15_t*>(workspace + w.trust);
  instance->weights = reinterpret_cast<SynthesisJointRecord*>(workspace + w.weights);
  instance->current.rotations = reinterpret_cast<QuatQ30*>(workspace + w.current_pose);
  instance->fading.rotations = reinterpret_cast<QuatQ30*>(workspace + w.fading_pose);
  instance->output = reinterpret_cast<QuatQ30*>(workspace + w.output);
  if (instance->model.classifier.header) {
    instance->feature_state = reinterpret_cast<FeatureState*>(workspace + w.feature_state);
    instance->history = reinterpret_cast<FeatureSample*>(workspace + w.history);
    instance->features = reinterpret_cast<q24_t*>(workspace + w.features);
    instance->decision_values = reinterpret_cast<int32_t*>(workspace + w.decision_values);
    instance->scaled = reinterpret_cast<int32_t*>(workspace + w.scaled);
    instance->svm_input = reinterpret_cast<int32_t*>(workspace + w.input);
    instance->kernel = reinterpret_cast<int32_t*>(workspace + w.kernel);
    instance->votes = reinterpret_cast<uint16_t*>(workspace + w.votes);
  }
  find_driver_joints(instance->model, instance->driver_joints);
  instance->wanted_bones = 0;
  for (size_t i = 0; i < instance->model.regression.size; ++i) {
    instance->wanted_bones |= user_bone_of_channel(instance->model.regression[i].user_channel);
  }
  instance->ease_step = ease_step(instance->model.settings->ease_frames);
}

void reset_state(puppet_instance* instance) {
  const model::ModelView& m = instance->model;
  const uint32_t joints = m.joint_count;
  instance->input = UserInput{};
  if (m.classifier.header) {
    // All zeros is the feature job's "no body yet" (features_job.h).
    memset(instance->feature_state, 0, sizeof(FeatureState));
    memset(instance->history, 0, sizeof(FeatureSample) * m.features->samples);
    memset(instance->features, 0, sizeof(q24_t) * kFeatureCount);
    memset(instance->decision_values, 0,
           sizeof(int32_t) * class_pairs(m.classifier.header->classes));
    switch_reset_state(*m.switching, &instance->switch_state);
  }
  instance->winner = -1;
  memset(instance->user_channels, 0, sizeof instance->user_channels);
  memset(instance->regressed, 0, sizeof(RotVecQ28) * joints);
  memset(instance->trust, 0, sizeof(weight_q15_t) * joints);
  // No trust yet: every weight is 0 and the first pose is the start class's base pose.
  update_user_drive(m, instance->driver_joints, 0, 0, false, instance->ease_step, instance->trust,
                    instance->weights);
  const int32_t start = m.settings->idle_class == model::kNoClass ? -1 : m.settings->idle_class;
  instance->current.class_index = start;
  instance->current.clock = ClipClock{0};
  instance->fading.class_index = start;
  instance->fading.clock = ClipClock{0};
  instance->fade_frame = 0;
  compose_class_pose(*instance, {instance->weights, joints}, &instance->current);
  memcpy(instance->output, instance->current.rotations, sizeof(QuatQ30) * joints);
  instance->output_root_mm = instance->current.root_mm;
  instance->frames = 0;
}

}  // namespace puppet::rt
