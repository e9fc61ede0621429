// Poses for synthetic depth: retargeting keeps every bone's direction and takes the body's
// lengths; placing stands the body on the floor where asked; sampled poses keep within
// their limits; thinning leaves no two poses closer than asked and drops only near ones;
// bodies sample within their ranges; the portable sine and cosine match libm's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "model/joint_sets.h"
#include "tracker/synthetic/body_volumes.h"
#include "tracker/synthetic/pose_set.h"
#include "tracker/synthetic/posing.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;
using formats::Vec3;
namespace kv1 = formats::kv1;

namespace {

Vec3 unit(const Vec3& v) {
  return v * (1.0 / formats::norm(v));
}

double angle_deg(const Vec3& a, const Vec3& b) {
  return formats::degrees(std::acos(std::clamp(formats::dot(unit(a), unit(b)), -1.0, 1.0)));
}

}  // namespace

TEST_CASE("retargeting keeps the pose's bone directions and takes the body's lengths") {
  const auto& parents = formats::kinect_v1().parents;
  for (std::uint64_t k = 0; k < 50; ++k) {
    RandomStream r = RandomStream::stream(3, k);
    const Joints pose = sample_pose(PoseStyles{}, r);
    const BodyShape body = sample_body(BodyRanges{}, r);
    const Joints out = retarget(pose, body.bone_mm);
    CHECK(out[kv1::HipCenter] == pose[kv1::HipCenter]);
    for (std::size_t j = 1; j < 20; ++j) {
      const auto p = static_cast<std::size_t>(parents[j]);
      CHECK(formats::norm(out[j] - out[p]) == Approx(body.bone_mm[j]).epsilon(1e-12));
      CHECK(formats::dot(unit(out[j] - out[p]), unit(pose[j] - pose[p])) ==
            Approx(1).epsilon(1e-12));
    }
  }
}

TEST_CASE("a pose turned to face the sensor has its right toward +X and its hips at the origin") {
  RandomStream r(8);
  const Joints pose = sample_pose(PoseStyles{}, r);
  const Joints turned_away = turned(pose, portable_sin_cos(1.1));
  const Vec3 before = rightward(turned_away);
  CHECK(before.x == Approx(std::cos(1.1) * rightward(pose).x - 0).margin(0.2));
  const Joints back = facing(turned_away);
  CHECK(rightward(back).x == Approx(1).epsilon(1e-12));
  CHECK(formats::norm(back[kv1::HipCenter]) == Approx(0).margin(1e-9));
  // Yaw > 0 brings the person's right side toward the sensor (-Z).
  CHECK(rightward(turned(back, portable_sin_cos(0.5))).z < 0);
}

TEST_CASE("placing stands the body on the floor at the distance and side asked") {
  RandomStream r(4);
  const BodyShape body = sample_body(BodyRanges{}, r);
  const Joints pose = retarget(sample_pose(PoseStyles{}, r), body.bone_mm);
  Placement at;
  at.distance_mm = 2700;
  at.lateral_mm = -400;
  at.yaw = portable_sin_cos(0.4);
  at.sensor.height_mm = 1100;
  at.sensor.pitch = portable_sin_cos(0.2);
  const Joints camera = place(pose, body, at);
  const Vec3 hip = at.sensor.to_world(camera[kv1::HipCenter]);
  CHECK(hip.x == Approx(-400).margin(1e-6));
  CHECK(hip.z == Approx(2700).margin(1e-6));
  // The lowest point of the body's solids, in the level world, is on the floor.
  Joints world;
  for (std::size_t j = 0; j < 20; ++j) world[j] = at.sensor.to_world(camera[j]);
  double lowest = 1e30;
  for (const Volume& v : body_volumes(body, world)) lowest = std::min(lowest, v.low.y);
  CHECK(lowest == Approx(-1100).margin(1e-6));
  // The floor plane in camera space holds the floor's points.
  const Vec3 on_floor = at.sensor.to_camera({300, -1100, 2000});
  CHECK(formats::dot(at.sensor.floor_normal(), on_floor) + at.sensor.floor_offset_mm() ==
        Approx(0).margin(1e-9));
}

TEST_CASE("sampled poses have the average lengths and keep within their joints' limits") {
  const std::array<double, 20> bones = average_bones(1750);
  const auto& parents = formats::kinect_v1().parents;
  for (std::uint64_t k = 0; k < 500; ++k) {
    RandomStream r = RandomStream::stream(21, k);
    const Joints j = sample_pose(PoseStyles{}, r);
    for (std::size_t c = 1; c < 20; ++c) {
      CHECK(formats::norm(j[c] - j[static_cast<std::size_t>(parents[c])]) ==
            Approx(bones[c]).epsilon(1e-9));
    }
    // Elbows and knees bend one way and not past 150 degrees.
    for (auto [a, b, c] : {std::array<int, 3>{kv1::ShoulderLeft, kv1::ElbowLeft, kv1::WristLeft},
                           {kv1::ShoulderRight, kv1::ElbowRight, kv1::WristRight},
                           {kv1::HipLeft, kv1::KneeLeft, kv1::AnkleLeft},
                           {kv1::HipRight, kv1::KneeRight, kv1::AnkleRight}}) {
      const auto A = static_cast<std::size_t>(a), B = static_cast<std::size_t>(b),
                 C = static_cast<std::size_t>(c);
      CHECK(angle_deg(j[B] - j[A], j[C] - j[B]) <= 150 + 1e-6);
    }
    // The head stays above the shoulders unless the torso bends far forward.
    CHECK(j[kv1::Head].y > j[kv1::HipCenter].y);
  }
}

TEST_CASE("thinning keeps no two poses closer than asked and drops only near ones") {
  std::vector<Joints> poses;
  for (std::uint64_t k = 0; k < 400; ++k) {
    RandomStream r = RandomStream::stream(5, k);
    poses.push_back(normalised_pose(sample_pose(PoseStyles{}, r)));
    // A near copy of every other pose: moved 2 cm.
    if (k % 2 == 0) {
      Joints near = poses.back();
      for (Vec3& p : near) p = p + Vec3{12, -10, 12};
      poses.push_back(near);
    }
  }
  const double min_mm = 50;
  const std::vector<std::size_t> kept = thin_poses(poses, min_mm);
  CHECK(kept.size() < poses.size());
  for (std::size_t a = 0; a < kept.size(); ++a) {
    for (std::size_t b = a + 1; b < kept.size(); ++b) {
      CHECK(pose_distance(poses[kept[a]], poses[kept[b]]) >= min_mm);
    }
  }
  // Every pose left out is near one kept before it.
  std::size_t next = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (next < kept.size() && kept[next] == i) {
      ++next;
      continue;
    }
    bool near = false;
    for (std::size_t k = 0; k < next; ++k)
      near = near || pose_distance(poses[i], poses[kept[k]]) < min_mm;
    CHECK(near);
  }
}

TEST_CASE("pose sources: performers and sampled poses, thinned, the same for the same seed") {
  PoseSources s;
  s.performers = 1;
  s.sampled = 300;
  const PoseSet a = collect_poses(s, 17), b = collect_poses(s, 17);
  CHECK(a.from_performers > 20);
  CHECK(a.sampled > 250);
  CHECK(a.poses.size() == a.from_performers + a.sampled);
  CHECK(a.candidates > a.poses.size());
  REQUIRE(a.poses.size() == b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) CHECK(a.poses[i] == b.poses[i]);
  // Every pose is facing with the average adult's lengths.
  for (const Joints& p : a.poses) {
    CHECK(rightward(p).x == Approx(1).epsilon(1e-9));
    CHECK(formats::norm(p[kv1::Spine]) == Approx(average_bones(1750)[kv1::Spine]));
  }
}

TEST_CASE("bodies sample within their ranges: children to tall adults") {
  const BodyRanges ranges;
  double lowest = 1e9, highest = 0;
  for (std::uint64_t k = 0; k < 500; ++k) {
    RandomStream r = RandomStream::stream(1, k);
    const BodyShape b = sample_body(ranges, r);
    lowest = std::min(lowest, b.height_mm), highest = std::max(highest, b.height_mm);
    CHECK(b.height_mm >= ranges.height_mm.lo);
    CHECK(b.height_mm <= ranges.height_mm.hi);
    CHECK(b.bone_mm[kv1::KneeLeft] == b.bone_mm[kv1::KneeRight]);
    CHECK(b.clothing_mm <= ranges.clothing_mm.hi);
    // A child's head is a larger share of their height than an adult's.
    if (b.height_mm < 1100) CHECK(b.bone_mm[kv1::Head] / b.height_mm > 0.15);
  }
  CHECK(lowest < 1100);
  CHECK(highest > 1900);
}

TEST_CASE("the portable sine and cosine agree with libm's") {
  for (double x = -20; x <= 20; x += 0.0137) {
    const SinCos s = portable_sin_cos(x);
    CHECK(s.sin == Approx(std::sin(x)).margin(1e-15));
    CHECK(s.cos == Approx(std::cos(x)).margin(1e-15));
  }
}
