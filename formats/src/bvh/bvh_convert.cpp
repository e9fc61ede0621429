// BvhFile <-> Character: Euler channels in degrees and file units on one side, quaternions
// and millimetres on the other.
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "bvh/bvh.h"
#include "bvh/bvh_common.h"

namespace puppet::formats {

namespace {

constexpr AxisOrder kZXY = {2, 0, 1};
// A translation this close to the offset (mm) is the offset: no position channels for it.
constexpr double kSameTranslationMm = 1e-6;

Vec3 unit_axis(int axis) {
  Vec3 v;
  v[axis] = 1;
  return v;
}

// Depth-first order of the joints (roots and children in index order), without recursion.
std::vector<int> depth_first(const Skeleton& skeleton) {
  const int n = static_cast<int>(skeleton.size());
  std::vector<std::vector<int>> children(skeleton.size());
  std::vector<int> stack;
  for (int j = n - 1; j >= 0; --j) {
    const int parent = skeleton.joints[j].parent;
    (parent < 0 ? stack : children[parent]).push_back(j);  // reversed: popped in index order
  }
  std::vector<int> order;
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    stack.insert(stack.end(), children[j].begin(), children[j].end());
  }
  return order;
}

// Names as the reader gives them back, unique; End Sites named as the reader names them.
void make_names_readable(Skeleton& skeleton) {
  std::unordered_set<std::string> taken;
  for (Joint& joint : skeleton.joints) {
    if (joint.is_end_site) continue;
    std::string base = bvh_detail::normalized_name(joint.name);
    if (base.empty()) base = "joint";
    std::string name = base;
    for (int n = 2; taken.count(name); ++n) name = base + "_" + std::to_string(n);
    taken.insert(name);
    joint.name = name;
  }
  bvh_detail::name_end_sites(skeleton);
}

bool translation_moves(const Motion& motion, std::size_t joint, const Vec3& offset) {
  for (std::size_t f = 0; f < motion.frame_count(); ++f) {
    const Vec3 d = motion.translation(f, joint) - offset;
    if (!(std::fabs(d.x) <= kSameTranslationMm && std::fabs(d.y) <= kSameTranslationMm &&
          std::fabs(d.z) <= kSameTranslationMm)) {
      return true;
    }
  }
  return false;
}

void check_motion(const Skeleton& skeleton, const Motion& motion) {
  skeleton.validate();
  const std::size_t n = skeleton.size();
  if (motion.joint_count != n || motion.rotations.size() != motion.translations.size() ||
      motion.rotations.size() % n != 0) {
    throw std::invalid_argument("motion '" + motion.name + "' does not fit skeleton '" +
                                skeleton.name + "' (" + std::to_string(n) + " joints)");
  }
  if (auto problem = bvh_detail::frame_time_problem(1 / motion.fps); !problem.empty()) {
    throw std::invalid_argument("motion '" + motion.name + "': " + problem);
  }
}

}  // namespace

Character to_character(const BvhFile& file, const std::string& clip_name) {
  bvh_detail::check_sizes(file);
  Character character;
  character.skeleton = file.skeleton;
  const std::size_t n = file.skeleton.size();
  Motion motion = Motion::rest_pose(file.skeleton, file.frame_count, 1 / file.frame_time_s);
  motion.name = clip_name;
  const double* value = file.values.data();
  for (std::size_t f = 0; f < file.frame_count; ++f) {
    for (std::size_t j = 0; j < n; ++j) {
      Quat rotation;
      Vec3& translation = motion.translation(f, j);
      for (BvhChannel channel : file.channels[j]) {
        const int axis = bvh_detail::axis_of(channel);
        if (bvh_detail::is_position(channel)) {
          translation[axis] = *value * file.scale_to_mm;
        } else {  // file order is multiplication order: Z X Y gives Rz * Rx * Ry
          rotation = rotation * axis_angle(unit_axis(axis), radians(*value));
        }
        ++value;
      }
      if (!file.channels[j].empty()) motion.rotation(f, j) = normalized(rotation);
    }
  }
  character.clips.push_back(std::move(motion));
  return character;
}

BvhFile from_character(const Skeleton& skeleton, const Motion& motion, const BvhOptions& options) {
  bvh_detail::check_scale(options.scale_to_mm);
  check_motion(skeleton, motion);
  const std::vector<int> order = depth_first(skeleton);
  std::vector<int> new_index(skeleton.size());
  for (std::size_t i = 0; i < order.size(); ++i) new_index[order[i]] = static_cast<int>(i);

  BvhFile out;
  out.scale_to_mm = options.scale_to_mm;
  out.frame_time_s = 1 / motion.fps;
  out.frame_count = motion.frame_count();
  out.skeleton.name = skeleton.name;
  out.skeleton.body = skeleton.body;
  std::vector<bool> has_children(skeleton.size(), false);
  for (const Joint& joint : skeleton.joints) {
    if (joint.parent >= 0) has_children[joint.parent] = true;
  }
  for (int old : order) {
    Joint joint = skeleton.joints[old];
    joint.parent = joint.parent < 0 ? -1 : new_index[joint.parent];
    joint.rest_rotation = Quat();  // the motion's rotations are absolute: nothing is lost
    // Only a childless non-root joint can be an End Site in a BVH file.
    joint.is_end_site = joint.is_end_site && joint.parent >= 0 && !has_children[old];
    std::vector<BvhChannel> channels;
    if (!joint.is_end_site) {
      if (joint.parent < 0 || translation_moves(motion, old, joint.offset)) {
        channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition};
      }
      channels.insert(channels.end(),
                      {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation});
    }
    out.skeleton.joints.push_back(std::move(joint));
    out.channels.push_back(std::move(channels));
  }
  make_names_readable(out.skeleton);

  out.values.reserve(out.frame_count * out.total_channels());
  for (std::size_t f = 0; f < out.frame_count; ++f) {
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (out.channels[i].empty()) continue;
      const std::size_t old = static_cast<std::size_t>(order[i]);
      if (out.channels[i].size() == 6) {
        const Vec3& t = motion.translation(f, old);
        for (int axis = 0; axis < 3; ++axis) out.values.push_back(t[axis] / out.scale_to_mm);
      }
      for (double angle : to_euler_degrees(kZXY, motion.rotation(f, old))) {
        out.values.push_back(angle);
      }
    }
  }
  return out;
}

}  // namespace puppet::formats
