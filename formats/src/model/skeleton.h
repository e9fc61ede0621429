// A skeleton as every format reader delivers it: joints in parent-before-child order,
// offsets in millimetres, and the body frame (which way is up and forward) when known.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "model/geometry.h"

namespace puppet::formats {

struct Joint {
  std::string name;
  int parent = -1;     // index into Skeleton::joints, always lower than this joint's index
  Vec3 offset;         // rest translation from the parent, millimetres, in the parent's frame
  Quat rest_rotation;  // rest local rotation (identity for BVH; the node rotation for glTF)
  // A leaf position with no rotation of its own (a BVH "End Site"): it gives the last bone
  // its direction and length; motions keep its rest transform.
  bool is_end_site = false;
};

// The skeleton's own axes in its root space. Readers fill what the format says
// (glTF: +Y up, +Z front; BVH: +Y up by convention, forward unknown); the trainer's
// body-frame estimation refines it for any rig (trainer/src/skeleton/body_frame.h).
struct BodyFrame {
  Vec3 up{0, 1, 0};
  Vec3 forward{0, 0, 1};
  bool forward_known = false;  // false when the format does not say which way the rig faces
};

struct Skeleton {
  std::string name;
  std::vector<Joint> joints;
  BodyFrame body;

  std::size_t size() const { return joints.size(); }
  int find(std::string_view joint_name) const;  // -1 when absent
  std::vector<int> children(int joint) const;
  int depth(int joint) const;  // 0 for a root

  // Throws std::invalid_argument naming the joint when: no joints, a parent index not
  // lower than the joint's own, duplicate or empty names, non-finite offsets or rotations.
  void validate() const;
};

}  // namespace puppet::formats
