// Where each piece of an instance's state lies in the caller's workspace. The model decides
// the sizes (joint count, classes); plan_workspace gives every array's offset, each on an
// 8-byte boundary, and the total puppet_workspace_size reports.
#pragma once

#include <stdint.h>

#include "model/model_view.h"

namespace puppet::rt {

struct WorkspaceLayout {
  uint32_t instance = 0;       // the puppet_instance record itself
  uint32_t driver_joints = 0;  // uint32[joints]
  uint32_t regressed = 0;      // RotVecQ28[joints]
  uint32_t trust = 0;          // weight_q15_t[joints]
  uint32_t weights = 0;        // SynthesisJointRecord[joints]
  uint32_t current_pose = 0;   // QuatQ30[joints]
  uint32_t fading_pose = 0;    // QuatQ30[joints]
  uint32_t output = 0;         // QuatQ30[joints]
  uint32_t total = 0;
};

WorkspaceLayout plan_workspace(const model::ModelView& model);

}  // namespace puppet::rt
