#include "model/skeleton.h"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace puppet::formats {

int Skeleton::find(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].parent == joint) out.push_back(static_cast<int>(i));
  }
  return out;
}

int Skeleton::depth(int joint) const {
  int d = 0;
  while (joints[joint].parent >= 0) {
    joint = joints[joint].parent;
    ++d;
  }
  return d;
}

static bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void Skeleton::validate() const {
  if (joints.empty()) throw std::invalid_argument("skeleton has no joints");
  std::unordered_set<std::string> seen;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    if (j.name.empty()) throw std::invalid_argument("joint " + std::to_string(i) + " has no name");
    if (!seen.insert(j.name).second) {
      throw std::invalid_argument("duplicate joint name '" + j.name + "'");
    }
    if (j.parent >= static_cast<int>(i) || j.parent < -1) {
      throw std::invalid_argument("joint '" + j.name + "' has parent index " +
                                  std::to_string(j.parent) + ", not before it");
    }
    const Quat& q = j.rest_rotation;
    if (!finite(j.offset) || !std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
        !std::isfinite(q.z)) {
      throw std::invalid_argument("joint '" + j.name + "' has a non-finite rest transform");
    }
  }
}

}  // namespace puppet::formats
