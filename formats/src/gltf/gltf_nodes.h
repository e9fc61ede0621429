// The node tree: validated parent links and validated local rest transforms.
#pragma once

#include <vector>

#include "gltf/gltf_document.h"
#include "model/geometry.h"

namespace puppet::formats::gltf_detail {

// A node's local transform in file units. glTF allows any scale; puppet's joints are rigid,
// so a uniform scale is kept as a factor the reader folds into the offsets below the node,
// and a non-uniform, sheared, mirrored or zero scale is refused.
struct NodeRest {
  Vec3 translation;
  Quat rotation;
  double scale = 1;
};

// Relative tolerance for calling a scale uniform: exporters leave float noise (1 vs
// 0.9999997) that is no real stretch.
constexpr double kUniformScaleTolerance = 1e-4;

NodeRest node_rest(const GltfDocument& doc, int node);

// Parent of every node, -1 for roots. Throws on a child index out of range, a node listed
// as a child twice (two parents), or a cycle.
std::vector<int> node_parents(const GltfDocument& doc);

// The node's name, or "node<i>" when it has none.
std::string node_name(const GltfDocument& doc, int node);

}  // namespace puppet::formats::gltf_detail
