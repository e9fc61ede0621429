// Scene mode: the floor is a plane where the sensor's height and tilt put it, the back wall
// where it stands, the raw disparity maps back to the depth in mm within its rounding, and
// the person's labelled frame is the person's pixels of the scene.
#include <catch2/catch.hpp>

#include <cmath>

#include "tracker/synthetic/calibration.h"
#include "tracker/synthetic/kinect_depth.h"
#include "tracker/synthetic/scene.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;
using formats::Vec3;

namespace {

// Quantisation only: the clean sensor without its bleed.
SensorSettings quantised_only() {
  SensorSettings s = msr_like_sensor();
  s.bleed_px = 0;
  return s;
}

SceneLayout room() {
  SceneLayout l;
  l.sensor.height_mm = 900;
  l.sensor.pitch = portable_sin_cos(0.15);  // looking down a little
  l.wall_distance_mm = 4200;
  Furniture box;
  box.x_mm = 1000;
  box.z_mm = 3000;
  l.furniture.push_back(box);
  RandomStream r(2);
  const BodyShape body = sample_body(BodyRanges{}, r);
  Placement at;
  at.distance_mm = 2500;
  at.sensor = l.sensor;
  l.people.push_back({body, place(retarget(sample_pose(PoseStyles{}, r), body.bone_mm), body, at)});
  return l;
}

}  // namespace

TEST_CASE("the floor is a plane at the sensor's height under its tilt; the wall where it stands") {
  const DepthCamera camera;
  const SceneLayout layout = room();
  RandomStream random(1);
  const SceneFrame f = render_scene(layout, camera, quantised_only(), random);
  std::size_t floor = 0, wall = 0;
  for (int row = 0; row < 240; ++row) {
    for (int col = 0; col < 320; ++col) {
      const std::size_t i = static_cast<std::size_t>(row * 320 + col);
      if (!f.depth_mm[i]) continue;
      // The true depth of the pixel's ray on the plane, from the plane's equation.
      const Vec3 ray = camera.point_at(col, row, 1.0);
      const Vec3 n = layout.sensor.floor_normal();
      if (f.what[i] == SceneThing::Floor) {
        const double t = -layout.sensor.floor_offset_mm() / formats::dot(n, ray);
        CHECK(std::fabs(f.depth_mm[i] - t) <= raw_step_mm(t) / 2 + 0.5);
        // And the measured point lies on the plane to within that step.
        const Vec3 p = camera.point_at(col, row, f.depth_mm[i]);
        CHECK(std::fabs(formats::dot(n, p) + layout.sensor.floor_offset_mm()) <=
              (raw_step_mm(t) / 2 + 0.5) * std::fabs(formats::dot(n, ray)));
        ++floor;
      } else if (f.what[i] == SceneThing::Wall) {
        const Vec3 d = layout.sensor.to_world(ray);
        const double t = layout.wall_distance_mm / d.z;
        CHECK(std::fabs(f.depth_mm[i] - t) <= raw_step_mm(t) / 2 + 0.5);
        ++wall;
      }
    }
  }
  CHECK(floor > 5000);
  CHECK(wall > 5000);
}

TEST_CASE("raw values map back to the depth within their rounding; 2047 where none") {
  const DepthCamera camera;
  SensorSettings s;  // the full model: noise, jitter, shadows, dropouts
  s.holes_per_frame = 3;
  RandomStream random(4);
  const SceneFrame f = render_scene(room(), camera, s, random);
  std::size_t none = 0;
  for (std::size_t i = 0; i < f.raw.size(); ++i) {
    if (f.raw[i] == kNoReading) {
      CHECK(f.depth_mm[i] == 0);
      ++none;
      continue;
    }
    CHECK(f.raw[i] < 2047);
    CHECK(std::fabs(millimetres_from_raw(f.raw[i]) - f.depth_mm[i]) <= 0.5);
    CHECK(std::lround(raw_from_millimetres(millimetres_from_raw(f.raw[i]))) == f.raw[i]);
  }
  CHECK(none > 0);  // shadows and dropouts leave some pixels without a reading
  CHECK(none < f.raw.size() / 4);
}

TEST_CASE("the scene's person frame is the person's pixels, labelled") {
  const DepthCamera camera;
  RandomStream random(6);
  const SceneFrame f = render_scene(room(), camera, quantised_only(), random);
  std::size_t person = 0;
  for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
    const bool is_person = f.what[i] == SceneThing::Person && f.depth_mm[i] != 0;
    CHECK((f.person.depth_mm[i] != 0) == is_person);
    CHECK((f.person.part[i] != kNoPart) == is_person);
    if (is_person) CHECK(f.person.depth_mm[i] == f.depth_mm[i]);
    person += is_person;
  }
  CHECK(person > 2000);
}

TEST_CASE("sampled scenes: deterministic, the person on the floor in front of the wall") {
  SceneRecipe r;
  r.frames.poses.performers = 0;
  r.frames.poses.sampled = 200;
  r.frames.body_count = 5;
  r.second_person = 1;
  const PoseSet poses = collect_poses(r.frames.poses, r.frames.seed);
  const std::vector<BodyShape> bodies = recipe_bodies(r.frames);
  bool second = false;
  for (std::size_t k = 0; k < 6; ++k) {
    const SceneFrame a = render_scene_frame(r, poses, bodies, k);
    const SceneFrame b = render_scene_frame(r, poses, bodies, k);
    CHECK(a.raw == b.raw);
    CHECK(a.person.part == b.person.part);
    CHECK(a.layout.wall_distance_mm > a.layout.people.front().joints[0].z);
    second = second || a.layout.people.size() > 1;
  }
  CHECK(second);
}
