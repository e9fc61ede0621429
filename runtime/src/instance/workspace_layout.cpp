#include "instance/workspace_layout.h"

#include "instance/instance.h"

namespace puppet::rt {
namespace {

// Hands out 8-byte aligned pieces in order. The joint count is at most 0xFFFF and records
// are a few dozen bytes, so every total stays far inside uint32.
struct Planner {
  uint32_t next = 0;
  uint32_t take(uint32_t bytes) {
    const uint32_t at = next;
    next = (next + bytes + 7u) & ~7u;
    return at;
  }
};

}  // namespace

WorkspaceLayout plan_workspace(const model::ModelView& model) {
  const uint32_t joints = model.joint_count;
  Planner p;
  WorkspaceLayout w;
  w.instance = p.take(sizeof(puppet_instance));
  w.driver_joints = p.take(4 * joints);
  w.regressed = p.take(static_cast<uint32_t>(sizeof(RotVecQ28)) * joints);
  w.trust = p.take(static_cast<uint32_t>(sizeof(weight_q15_t)) * joints);
  w.weights = p.take(static_cast<uint32_t>(sizeof(SynthesisJointRecord)) * joints);
  w.current_pose = p.take(static_cast<uint32_t>(sizeof(QuatQ30)) * joints);
  w.fading_pose = p.take(static_cast<uint32_t>(sizeof(QuatQ30)) * joints);
  w.output = p.take(static_cast<uint32_t>(sizeof(QuatQ30)) * joints);
  w.total = p.next;
  return w;
}

}  // namespace puppet::rt
