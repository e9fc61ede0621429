// Real mocap as a Kinect user: the Bandai Namco and CMU clips of ../shared/data/bvh, through
// the BVH reader, the built-in name maps and user_frames_from_motion. Checks what the
// conventions promise: the user faces the sensor (right side at larger X), a raised right
// hand rises above the head, a walk along +Z in the data approaches the sensor.
#include <catch2/catch.hpp>

#include "bvh/bvh.h"
#include "skeleton/user_frames_from_motion.h"
#include "test_paths.h"

using namespace puppet;
namespace kv1 = formats::kv1;

static formats::Recording convert(const std::string& relative, double bvh_scale_to_mm) {
  formats::BvhOptions options;
  options.scale_to_mm = bvh_scale_to_mm;
  formats::BvhFile bvh = formats::read_bvh(test::shared_data(relative), options);
  formats::Character c = formats::to_character(bvh, "clip");
  std::optional<formats::JointNameMap> map = trainer::guess_kinect_v1_map(c.skeleton);
  REQUIRE(map);
  return trainer::user_frames_from_motion(c.skeleton, c.clips.at(0), *map);
}

static const formats::Vec3& at(const formats::UserFrame& f, int joint) {
  return f.position_mm[static_cast<std::size_t>(joint)];
}

TEST_CASE("Bandai Namco: raise-up-right-hand raises the user's right hand, on the right") {
  formats::Recording rec =
      convert("bvh/bandai-namco/dataset-2_raise-up-right-hand_normal_001.bvh", 10);  // cm
  REQUIRE(rec.frames.size() > 10);
  const formats::UserFrame& first = rec.frames.front();
  // Standing 2.5 m in front of the sensor, hips about 0.9 m up (lens at 1 m).
  CHECK(at(first, kv1::HipCenter).z == Approx(2500).margin(1));
  CHECK(at(first, kv1::HipCenter).y == Approx(-80).margin(100));
  CHECK(at(first, kv1::Head).y > at(first, kv1::ShoulderCenter).y);
  CHECK(at(first, kv1::ShoulderRight).x > at(first, kv1::ShoulderLeft).x + 150);
  CHECK(at(first, kv1::HipRight).x > at(first, kv1::HipLeft).x);

  std::size_t top = 0;
  for (std::size_t f = 0; f < rec.frames.size(); ++f) {
    if (at(rec.frames[f], kv1::HandRight).y > at(rec.frames[top], kv1::HandRight).y) top = f;
  }
  const formats::UserFrame& raised = rec.frames[top];
  INFO("highest right hand at frame " << top);
  CHECK(at(raised, kv1::HandRight).y > at(raised, kv1::Head).y);
  CHECK(at(raised, kv1::HandRight).x > at(raised, kv1::HandLeft).x);
  CHECK(at(raised, kv1::HandLeft).y < at(raised, kv1::Spine).y);  // the left hand stays down
}

TEST_CASE("CMU: the walk along +Z approaches the sensor, sides the right way round") {
  formats::Recording rec = convert("bvh/cmu/131_01.bvh", 56.444);  // 1 CMU unit = 5.6444 cm
  REQUIRE(rec.frames.size() > 100);
  const formats::UserFrame& first = rec.frames.front();
  const formats::UserFrame& last = rec.frames.back();
  CHECK(at(first, kv1::ShoulderRight).x > at(first, kv1::ShoulderLeft).x);
  CHECK(at(first, kv1::HipRight).x > at(first, kv1::HipLeft).x);
  CHECK(at(last, kv1::HipCenter).z < at(first, kv1::HipCenter).z - 500);
  CHECK(at(first, kv1::Head).y > at(first, kv1::HipCenter).y + 400);
}
