#include "tracker/synthetic/posing.h"

#include <algorithm>
#include <cmath>

#include "model/joint_sets.h"
#include "tracker/synthetic/body_volumes.h"
#include "tracker/synthetic/vectors.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;
namespace kv1 = formats::kv1;

Vec3 turn(const Vec3& p, SinCos a) {
  return {p.x * a.cos + p.z * a.sin, p.y, -p.x * a.sin + p.z * a.cos};
}

}  // namespace

Joints retarget(const Joints& pose, const std::array<double, 20>& bone_mm) {
  const auto& parents = formats::kinect_v1().parents;
  Joints out = pose;
  std::array<Vec3, 20> direction{};
  direction[kv1::HipCenter] = {0, 1, 0};
  for (std::size_t j = 1; j < 20; ++j) {  // parents come before their children
    const auto p = static_cast<std::size_t>(parents[j]);
    direction[j] = unit_or(pose[j] - pose[p], direction[p]);
    out[j] = out[p] + direction[j] * bone_mm[j];
  }
  return out;
}

Vec3 rightward(const Joints& j) {
  Vec3 r = (j[kv1::ShoulderRight] - j[kv1::ShoulderLeft]) + (j[kv1::HipRight] - j[kv1::HipLeft]);
  r.y = 0;
  return unit_or(r, {1, 0, 0});
}

Joints facing(const Joints& joints) {
  const Vec3 r = rightward(joints);
  const Vec3 hip = joints[kv1::HipCenter];
  Joints out;
  for (std::size_t j = 0; j < 20; ++j) out[j] = turn(joints[j] - hip, {r.z, r.x});
  return out;
}

Joints turned(const Joints& joints, SinCos yaw) {
  Joints out;
  for (std::size_t j = 0; j < 20; ++j) out[j] = turn(joints[j], yaw);
  return out;
}

Vec3 SensorPose::to_camera(const Vec3& w) const {
  return {w.x, w.y * pitch.cos + w.z * pitch.sin, -w.y * pitch.sin + w.z * pitch.cos};
}

Vec3 SensorPose::to_world(const Vec3& c) const {
  return {c.x, c.y * pitch.cos - c.z * pitch.sin, c.y * pitch.sin + c.z * pitch.cos};
}

Vec3 SensorPose::floor_normal() const {
  return {0, pitch.cos, -pitch.sin};
}

Joints place(const Joints& facing_pose, const BodyShape& body, const Placement& placement) {
  const Joints standing = turned(facing_pose, placement.yaw);
  double lowest = 1e30;
  for (const Volume& v : body_volumes(body, standing)) lowest = std::min(lowest, v.low.y);
  const Vec3 shift{placement.lateral_mm, -placement.sensor.height_mm - lowest,
                   placement.distance_mm};
  Joints out;
  for (std::size_t j = 0; j < 20; ++j) out[j] = placement.sensor.to_camera(standing[j] + shift);
  return out;
}

}  // namespace puppet::trainer::tracker::synthetic
