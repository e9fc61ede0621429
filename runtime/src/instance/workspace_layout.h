// Where each piece of an instance's state lies in the caller's workspace. The model decides
// the sizes (joint count, the classifier's dimensions); plan_workspace gives every array's
// offset, each on an 8-byte boundary, and the total puppet_workspace_size reports.
//
// Two kinds of memory: state kept between frames, and the frame's scratch, which two stages
// of a frame use one after the other and so share: the classifier's (scaled features, SVM
// input, kernel values, votes) is done with before the regression and the poses are made.
#pragma once

#include <stdint.h>

#include "model/model_view.h"

namespace puppet::rt {

struct WorkspaceLayout {
  uint32_t instance = 0;  // the puppet_instance record itself
  // Kept between frames.
  uint32_t driver_joints = 0;    // uint32[joints] (made at init)
  uint32_t trust = 0;            // weight_q15_t[joints]
  uint32_t output = 0;           // QuatQ30[joints]
  uint32_t feature_state = 0;    // FeatureState (classifier only, as the four below)
  uint32_t history = 0;          // FeatureSample[samples]
  uint32_t features = 0;         // q24_t[kFeatureCount]
  uint32_t decision_values = 0;  // int32[class pairs]
  // The frame's scratch: the classifier's ...
  uint32_t scaled = 0;  // int32[scaled_dims]
  uint32_t input = 0;   // int32[dims]
  uint32_t kernel = 0;  // int32[support vectors]
  uint32_t votes = 0;   // uint16[model classes]
  // ... then, over the same bytes, the regression's and the poses'.
  uint32_t regressed = 0;     // RotVecQ28[joints]
  uint32_t weights = 0;       // SynthesisJointRecord[joints]
  uint32_t current_pose = 0;  // QuatQ30[joints]
  uint32_t fading_pose = 0;   // QuatQ30[joints]
  uint32_t total = 0;
};

WorkspaceLayout plan_workspace(const model::ModelView& model);

}  // namespace puppet::rt
