#include <catch2/catch.hpp>

#include <stdexcept>

#include "project/joint_map.h"
#include "skeleton/user_frames_from_motion.h"

using namespace puppet;
using formats::Joint;
using formats::TrackingState;
using formats::Vec3;
namespace kv1 = formats::kv1;

// A small actor in the mocap convention (centimetres, +Y up, facing +Z, so the actor's left
// is +X). The right leg is left out on purpose.
static formats::Skeleton actor() {
  formats::Skeleton s;
  s.name = "actor";
  s.joints = {
      Joint{"Hips", -1, {0, 100, 0}, {}},    Joint{"Spine", 0, {0, 10, 0}, {}},
      Joint{"Neck", 1, {0, 40, 0}, {}},      Joint{"Head", 2, {0, 15, 0}, {}},
      Joint{"LShoulder", 2, {20, 0, 0}, {}}, Joint{"LElbow", 4, {0, -30, 0}, {}},
      Joint{"LHand", 5, {0, -25, 0}, {}},    Joint{"RShoulder", 2, {-20, 0, 0}, {}},
      Joint{"RElbow", 7, {0, -30, 0}, {}},   Joint{"RHand", 8, {0, -25, 0}, {}},
      Joint{"LHip", 0, {10, 0, 0}, {}},      Joint{"LKnee", 10, {0, -45, 0}, {}},
      Joint{"LFoot", 11, {0, -45, 0}, {}},
  };
  return s;
}

static formats::JointNameMap actor_map() {
  return formats::parse_joint_map(
      "HipCenter=Hips, Spine=Spine, ShoulderCenter=Neck, Head=Head\n"
      "ShoulderLeft=LShoulder, ElbowLeft=LElbow, HandLeft=LHand\n"
      "ShoulderRight=RShoulder, ElbowRight=RElbow, HandRight=RHand\n"
      "HipLeft=LHip, KneeLeft=LKnee, FootLeft=LFoot\n",
      "actor.map");
}

static void check_at(const formats::UserFrame& f, int joint, Vec3 expected) {
  INFO("joint " << formats::kinect_v1().names[static_cast<std::size_t>(joint)]);
  const Vec3& p = f.position_mm[static_cast<std::size_t>(joint)];
  CHECK(p.x == Approx(expected.x).margin(1e-6));
  CHECK(p.y == Approx(expected.y).margin(1e-6));
  CHECK(p.z == Approx(expected.z).margin(1e-6));
}

TEST_CASE("a mocap actor lands in Kinect camera space facing the sensor") {
  formats::Skeleton s = actor();
  formats::Motion m = formats::Motion::rest_pose(s, 2, 30);
  m.name = "raise";
  m.translation(0, 0) = {30, 100, 50};  // off the origin: recentring puts it on the axis
  m.translation(1, 0) = {30, 100, 80};  // one step along +Z: toward the sensor
  // Frame 1: the right arm swings up (a half turn about the actor's forward axis).
  m.rotation(1, 7) = formats::axis_angle({0, 0, 1}, formats::kPi);

  trainer::UserFramesOptions options;
  options.scale_to_mm = 10;
  formats::Recording rec = trainer::user_frames_from_motion(s, m, actor_map(), options);
  REQUIRE(rec.frames.size() == 2);
  CHECK(rec.joints.name == "kinect-v1");
  CHECK(rec.metadata.at("motion") == "raise");
  CHECK(rec.frames[1].time_s == Approx(1.0 / 30));

  const formats::UserFrame& f0 = rec.frames[0];
  check_at(f0, kv1::HipCenter, {0, 0, 2500});  // on the axis, 2.5 m out, hips 1 m up = lens
  check_at(f0, kv1::Head, {0, 650, 2500});
  check_at(f0, kv1::ShoulderLeft, {-200, 500, 2500});
  check_at(f0, kv1::ShoulderRight, {200, 500, 2500});  // the user's right: larger X
  check_at(f0, kv1::HandRight, {200, -50, 2500});
  check_at(f0, kv1::FootLeft, {-100, -900, 2500});  // 10 cm up; the floor is at -1000
  CHECK(f0.position_mm[kv1::HandRight].x > f0.position_mm[kv1::HandLeft].x);

  const formats::UserFrame& f1 = rec.frames[1];
  check_at(f1, kv1::HipCenter, {0, 0, 2200});  // walking +Z in the data approaches the sensor
  check_at(f1, kv1::ElbowRight, {200, 800, 2200});
  check_at(f1, kv1::HandRight, {200, 1050, 2200});
  CHECK(f1.position_mm[kv1::HandRight].y > f1.position_mm[kv1::Head].y);
  check_at(f1, kv1::HandLeft, {-200, -50, 2200});  // the left arm stays down

  // Mapped joints are tracked; unmapped ones sit at their nearest mapped ancestor.
  for (int j : {kv1::HipCenter, kv1::Head, kv1::HandRight, kv1::FootLeft}) {
    CHECK(f1.state[static_cast<std::size_t>(j)] == TrackingState::Tracked);
  }
  for (int j : {kv1::WristLeft, kv1::WristRight, kv1::AnkleLeft, kv1::HipRight, kv1::FootRight}) {
    CHECK(f1.state[static_cast<std::size_t>(j)] == TrackingState::NotTracked);
  }
  CHECK(f1.position_mm[kv1::WristRight] == f1.position_mm[kv1::ElbowRight]);
  CHECK(f1.position_mm[kv1::AnkleLeft] == f1.position_mm[kv1::KneeLeft]);
  CHECK(f1.position_mm[kv1::FootRight] == f1.position_mm[kv1::HipCenter]);
}

TEST_CASE("options: no recentring, distance and camera height") {
  formats::Skeleton s = actor();
  formats::Motion m = formats::Motion::rest_pose(s, 1, 120);
  trainer::UserFramesOptions options;
  options.recenter = false;
  options.distance_mm = 3000;
  options.camera_height_mm = 800;
  formats::Recording rec = trainer::user_frames_from_motion(s, m, actor_map(), options);
  // Units: scale 1, so the rest hips (0, 100, 0) are 100 mm up: 700 mm below the lens.
  check_at(rec.frames[0], kv1::HipCenter, {0, -700, 3000});
  check_at(rec.frames[0], kv1::ShoulderRight, {20, -650, 3000});
}

TEST_CASE("unmapped joints follow parents that come later in the set (Kinect v2)") {
  formats::Skeleton s = actor();
  formats::Motion m = formats::Motion::rest_pose(s, 1, 30);
  trainer::UserFramesOptions options;
  options.joints = formats::kinect_v2();
  formats::JointNameMap map;
  map.set("SpineBase", "Hips");
  map.set("SpineShoulder", "Neck");  // index 20, the parent of Neck (2) and the shoulders
  formats::Recording rec = trainer::user_frames_from_motion(s, m, map, options);
  const formats::UserFrame& f = rec.frames[0];
  CHECK(f.position_mm[formats::kv2::Neck] == f.position_mm[formats::kv2::SpineShoulder]);
  CHECK(f.position_mm[formats::kv2::HandTipLeft] == f.position_mm[formats::kv2::SpineShoulder]);
  CHECK(f.position_mm[formats::kv2::KneeLeft] == f.position_mm[formats::kv2::SpineBase]);
  CHECK(f.state[formats::kv2::SpineShoulder] == TrackingState::Tracked);
  CHECK(f.state[formats::kv2::Neck] == TrackingState::NotTracked);
}

TEST_CASE("bad maps and mismatched motions are refused") {
  formats::Skeleton s = actor();
  formats::Motion m = formats::Motion::rest_pose(s, 1, 30);
  formats::JointNameMap bad_target;
  bad_target.set("Tail", "Hips");
  CHECK_THROWS_AS(trainer::user_frames_from_motion(s, m, bad_target), std::invalid_argument);
  formats::JointNameMap bad_source;
  bad_source.set("HandLeft", "lhand");
  CHECK_THROWS_WITH(trainer::user_frames_from_motion(s, m, bad_source), Catch::Contains("lhand"));
  formats::Motion short_motion = m;
  short_motion.joint_count = 3;
  CHECK_THROWS_AS(trainer::user_frames_from_motion(s, short_motion, actor_map()),
                  std::invalid_argument);
  trainer::UserFramesOptions zero;
  zero.scale_to_mm = 0;
  CHECK_THROWS_AS(trainer::user_frames_from_motion(s, m, actor_map(), zero), std::invalid_argument);
}

static formats::Skeleton named(std::initializer_list<const char*> names) {
  formats::Skeleton s;
  int parent = -1;
  for (const char* n : names) {
    s.joints.push_back(Joint{n, parent, {0, 1, 0}, {}});
    ++parent;
  }
  return s;
}

TEST_CASE("the CMU and Bandai Namco namings are recognised by name") {
  formats::Skeleton cmu =
      named({"Hips",         "LHipJoint",     "LeftHip",    "LeftKnee",   "LeftAnkle", "LeftToe",
             "RHipJoint",    "RightHip",      "RightKnee",  "RightAnkle", "RightToe",  "lowerback",
             "Chest",        "Chest2",        "lowerneck",  "Neck",       "Head",      "LeftCollar",
             "LeftShoulder", "LeftElbow",     "LeftWrist",  "lhand",      "LFingers",  "LThumb",
             "RightCollar",  "RightShoulder", "RightElbow", "RightWrist", "rhand",     "RFingers",
             "RThumb"});
  std::optional<formats::JointNameMap> m = trainer::guess_kinect_v1_map(cmu);
  REQUIRE(m);
  CHECK(m->entries.size() == 20);
  CHECK(*m->source_of("HandLeft") == "lhand");
  CHECK(*m->source_of("FootRight") == "RightToe");
  CHECK(*m->source_of("ShoulderCenter") == "lowerneck");

  formats::Skeleton bandai =
      named({"joint_Root", "Hips",       "Spine",      "Chest",      "Neck",       "Head",
             "Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L",     "Shoulder_R", "UpperArm_R",
             "LowerArm_R", "Hand_R",     "UpperLeg_L", "LowerLeg_L", "Foot_L",     "Toes_L",
             "UpperLeg_R", "LowerLeg_R", "Foot_R",     "Toes_R"});
  m = trainer::guess_kinect_v1_map(bandai);
  REQUIRE(m);
  CHECK(m->entries.size() == 20);
  CHECK(*m->source_of("ShoulderRight") == "UpperArm_R");
  CHECK(*m->source_of("HandRight") == "Hand_R");
  CHECK(*m->source_of("AnkleLeft") == "Foot_L");

  CHECK(!trainer::guess_kinect_v1_map(actor()));
  // Every name of the map must be there: CMU without its right hand is not recognised.
  cmu.joints[28].name = "RightHand";
  CHECK(!trainer::guess_kinect_v1_map(cmu));
}
