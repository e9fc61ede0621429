// A visible stand-in for a character's skin: one thin box per bone (parent joint to child
// joint), rigidly weighted to the parent, so viewers and Blender show the armature moving.
#pragma once

#include <cstdint>
#include <vector>

#include "model/geometry.h"

namespace puppet::formats::gltf_detail {

struct StickMesh {
  std::vector<float> positions;        // xyz per vertex, bind pose, file units
  std::vector<std::uint16_t> joints;   // JOINTS_0, 4 per vertex
  std::vector<float> weights;          // WEIGHTS_0, 4 per vertex
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

// `world` holds each joint's bind-pose position; `parent` the skeleton's parent indices.
// A rig without any bone of non-zero length gets one small cube on joint 0.
StickMesh make_stick_mesh(const std::vector<Vec3>& world, const std::vector<int>& parent);

}  // namespace puppet::formats::gltf_detail
