#include "stick_figure.h"

#include <algorithm>
#include <cmath>

#include "model/joint_sets.h"
#include "model/world_pose.h"

namespace puppet::drivers::cli {
namespace {

// Turned 35 degrees about the up axis and looked at 15 degrees from above: a straight front
// view hides everything that moves toward the viewer (a creature's ears going back).
constexpr double kYaw = 35 * formats::kPi / 180, kPitch = 15 * formats::kPi / 180;

// The scale and offset that put [low, high] into `box`, centred, 8% margin on every side.
struct Fit {
  double scale = 1, x = 0, y = 0;
  Fit(Point2 low, Point2 high, const Box& box) {
    const double w = std::max(high.x - low.x, 1e-9), h = std::max(high.y - low.y, 1e-9);
    scale = 0.84 * std::min(box.width / w, box.height / h);
    x = box.x + box.width / 2 - scale * (low.x + high.x) / 2;
    y = box.y + box.height / 2 + scale * (low.y + high.y) / 2;  // y up in, down out
  }
  Point2 operator()(Point2 p) const { return {x + scale * p.x, y - scale * p.y}; }
};

}  // namespace

ClipFigure::ClipFigure(const formats::Skeleton& skeleton, const formats::Motion& clip)
    : joints_(skeleton.size()), frames_(clip.frame_count()), fps_(clip.fps) {
  std::vector<bool> has_child(joints_, false);
  for (const formats::Joint& j : skeleton.joints) {
    parent_.push_back(j.parent);
    if (j.parent >= 0) has_child[static_cast<std::size_t>(j.parent)] = true;
  }
  // A leaf's rotation moves nothing below it (a creature's ear tip is the last joint), so each
  // leaf gets a stub of half its bone's length, turned with it.
  for (std::size_t j = 0; j < joints_; ++j) {
    if (!has_child[j] && parent_[j] >= 0) leaves_.push_back(j);
  }
  // The rig's body frame: right = up x forward, so that +forward comes toward the viewer.
  const formats::Vec3 up = skeleton.body.up, forward = skeleton.body.forward;
  const formats::Vec3 right = formats::cross(up, forward);
  const double cy = std::cos(kYaw), sy = std::sin(kYaw), cp = std::cos(kPitch),
               sp = std::sin(kPitch);
  auto project = [&](const formats::Vec3& p) {
    const double r = formats::dot(p, right), u = formats::dot(p, up),
                 toward = formats::dot(p, forward);
    const double x = cy * r + sy * toward, depth = -sy * r + cy * toward;
    return Point2{x, cp * u - sp * depth};
  };
  low_ = {INFINITY, INFINITY};
  high_ = {-INFINITY, -INFINITY};
  for (std::size_t f = 0; f < frames_; ++f) {
    const formats::WorldPose pose = formats::world_pose(skeleton, clip, f);
    std::vector<formats::Vec3> points = pose.position;
    for (std::size_t j : leaves_) {
      points.push_back(pose.position[j] +
                       formats::rotate(pose.rotation[j], clip.translation(f, j) * 0.5));
    }
    for (const formats::Vec3& p : points) {
      const Point2 q = project(p);
      points_.push_back(q);
      low_ = {std::min(low_.x, q.x), std::min(low_.y, q.y)};
      high_ = {std::max(high_.x, q.x), std::max(high_.y, q.y)};
    }
  }
}

std::vector<Line2> ClipFigure::bones(double clip_time_s, const Box& box) const {
  std::vector<Line2> lines;
  if (frames_ == 0) return lines;
  const double at = std::round(std::max(0.0, clip_time_s) * fps_);
  const std::size_t frame = std::min(frames_ - 1, static_cast<std::size_t>(at));
  const Fit fit(low_, high_, box);
  const Point2* p = &points_[frame * (joints_ + leaves_.size())];
  for (std::size_t j = 0; j < joints_; ++j) {
    if (parent_[j] >= 0) lines.push_back({fit(p[parent_[j]]), fit(p[j])});
  }
  for (std::size_t k = 0; k < leaves_.size(); ++k) {
    lines.push_back({fit(p[leaves_[k]]), fit(p[joints_ + k])});
  }
  return lines;
}

std::vector<Line2> user_bones(const puppet_user_frame& user, const Box& box) {
  std::vector<Line2> lines;
  if (!user.user_present) return lines;
  const auto& centre = user.position_mm[formats::kv1::HipCenter];
  const double half = 1200;  // 2.4 m high around the hips
  const Fit fit({centre[0] - half, centre[1] - half}, {centre[0] + half, centre[1] + half}, box);
  const formats::JointSet& set = formats::kinect_v1();
  auto seen = [&](int j) {
    return user.tracking[j] == PUPPET_TRACKED || user.tracking[j] == PUPPET_INFERRED;
  };
  for (std::size_t j = 0; j < set.size(); ++j) {
    const int parent = set.parents[j];
    if (parent < 0 || !seen(static_cast<int>(j)) || !seen(parent)) continue;
    auto at = [&](int k) {
      return fit({static_cast<double>(user.position_mm[k][0]),
                  static_cast<double>(user.position_mm[k][1])});
    };
    lines.push_back({at(parent), at(static_cast<int>(j))});
  }
  return lines;
}

}  // namespace puppet::drivers::cli
