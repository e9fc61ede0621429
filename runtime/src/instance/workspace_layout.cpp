#include "instance/workspace_layout.h"

#include "instance/instance.h"
#include "jobs/workspace_planner.h"

namespace puppet::rt {
namespace {

// Every count is at most 0xFFFF records of at most a few hundred bytes, so every total stays
// far inside uint32.
using Planner = WorkspacePlanner;

template <typename T>
uint32_t bytes(uint32_t count) {
  return static_cast<uint32_t>(sizeof(T)) * count;
}

}  // namespace

WorkspaceLayout plan_workspace(const model::ModelView& model) {
  const uint32_t joints = model.joint_count;
  Planner p;
  WorkspaceLayout w;
  w.instance = p.take(sizeof(puppet_instance));
  w.driver_joints = p.take(bytes<uint32_t>(joints));
  w.trust = p.take(bytes<weight_q15_t>(joints));
  w.output = p.take(bytes<QuatQ30>(joints));
  const ClassifierHeader* h = model.classifier.header;
  if (h) {
    w.feature_state = p.take(sizeof(FeatureState));
    w.history = p.take(bytes<FeatureSample>(model.features->samples));
    w.features = p.take(bytes<q24_t>(kFeatureCount));
    w.decision_values = p.take(bytes<int32_t>(static_cast<uint32_t>(class_pairs(h->classes))));
  }
  const uint32_t scratch = p.next;
  if (h) {
    w.scaled = p.take(bytes<int32_t>(h->scaled_dims));
    w.input = p.take(bytes<int32_t>(h->dims));
    w.kernel = p.take(bytes<int32_t>(h->support_vectors));
    w.votes = p.take(bytes<uint16_t>(h->classes));
  }
  const uint32_t classifier_end = p.next;
  p.next = scratch;
  w.regressed = p.take(bytes<RotVecQ28>(joints));
  w.weights = p.take(bytes<SynthesisJointRecord>(joints));
  w.current_pose = p.take(bytes<QuatQ30>(joints));
  w.fading_pose = p.take(bytes<QuatQ30>(joints));
  w.total = p.next > classifier_end ? p.next : classifier_end;
  return w;
}

}  // namespace puppet::rt
