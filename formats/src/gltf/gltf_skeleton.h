// Which nodes become puppet joints and how their transforms compose: the skin's joints, the
// ancestors that join them into one tree, minus the excluded names. A kept joint's local
// transform is the composition of the nodes from just below its kept parent down to its own
// node (for the root: from the top of the node tree), so dropped helpers and the nodes above
// the armature keep their effect on the pose.
#pragma once

#include <vector>

#include "gltf/gltf.h"
#include "gltf/gltf_document.h"
#include "model/skeleton.h"

namespace puppet::formats::gltf_detail {

struct RigidPose {
  Quat rotation;
  Vec3 translation;  // millimetres
};

struct SkeletonPlan {
  Skeleton skeleton;
  std::vector<int> joint_node;  // per joint: its node
  std::vector<std::vector<int>>
      chain;                         // per joint: nodes to compose, top first, ending in its node
  std::vector<char> relevant;        // per node: on some chain, so its animation matters
  std::vector<double> unit_to_mm;    // per node: its translations (file units) to mm,
                                     // with the ancestors' uniform scales folded in
  std::vector<RigidPose> node_rest;  // per node, where relevant: rest pose in mm
};

SkeletonPlan plan_skeleton(const GltfDocument& doc, const GltfOptions& options);

// node_pose[chain[0]] * node_pose[chain[1]] * ... (parent first).
RigidPose compose_chain(const std::vector<int>& chain, const std::vector<RigidPose>& node_pose);

}  // namespace puppet::formats::gltf_detail
