#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

#include "fit/character_angles.h"

using namespace puppet;
using formats::Quat;

static formats::Skeleton two_joints() {
  formats::Skeleton s;
  s.name = "lamp";
  formats::Joint base{"Base", -1, {0, 0, 0}, formats::axis_angle({0, 0, 1}, 0.4)};
  formats::Joint head{"Head", 0, {0, 100, 0}, formats::axis_angle({0.6, 0, 0.8}, -2.0)};
  s.joints = {base, head};
  return s;
}

// Distance between the rotations' quaternions, allowing for the double cover (q and -q).
// (angle_between goes through acos, which cannot resolve angles below ~3e-8.)
static double rotation_gap(const Quat& a, const Quat& b) {
  double same = 0, opposite = 0;
  const double pa[4] = {a.w, a.x, a.y, a.z}, pb[4] = {b.w, b.x, b.y, b.z};
  for (int i = 0; i < 4; ++i) {
    same = std::max(same, std::abs(pa[i] - pb[i]));
    opposite = std::max(opposite, std::abs(pa[i] + pb[i]));
  }
  return std::min(same, opposite);
}

TEST_CASE("character channels: channels -> rotation -> channels round trip") {
  const formats::Skeleton skeleton = two_joints();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int trial = 0; trial < 500; ++trial) {
    // Rotation vectors of every length up to just short of half a turn (at exactly pi the
    // axis' sign is a choice).
    double v[3] = {uniform(random), uniform(random), uniform(random)};
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double scale = (trial % 5 == 0 ? 1e-9 : 3.1 * std::abs(uniform(random))) / length;
    for (double& x : v) x *= scale;
    formats::Motion motion = formats::Motion::rest_pose(skeleton, 1, 30);
    motion.rotation(0, 1) = trainer::character_rotation(skeleton.joints[1], v);
    const std::vector<double> back = trainer::character_channels(skeleton, motion, 0);
    REQUIRE(back.size() == 6);
    for (int i = 0; i < 3; ++i) {
      CHECK(back[static_cast<std::size_t>(i)] == Approx(0).margin(1e-12));  // the base at rest
      CHECK(back[static_cast<std::size_t>(3 + i)] == Approx(v[i]).margin(1e-12));
    }
  }
}

TEST_CASE("character channels: rotation -> channels -> rotation, either hemisphere") {
  const formats::Skeleton skeleton = two_joints();
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const Quat q =
        formats::normalized({normal(random), normal(random), normal(random), normal(random)});
    for (const Quat& given : {q, Quat{-q.w, -q.x, -q.y, -q.z}}) {
      formats::Motion motion = formats::Motion::rest_pose(skeleton, 1, 30);
      motion.rotation(0, 1) = given;
      const std::vector<double> c = trainer::character_channels(skeleton, motion, 0);
      const double norm = std::sqrt(c[3] * c[3] + c[4] * c[4] + c[5] * c[5]);
      CHECK(norm <= formats::kPi + 1e-12);
      CHECK(rotation_gap(trainer::character_rotation(skeleton.joints[1], &c[3]), q) < 1e-12);
    }
  }
}

TEST_CASE("character channels: the rest rotation is zero and known turns read as such") {
  const formats::Skeleton skeleton = two_joints();
  formats::Motion motion = formats::Motion::rest_pose(skeleton, 2, 30);
  // Frame 1: the head turned 0.5 rad about its rest frame's y axis.
  motion.rotation(1, 1) = skeleton.joints[1].rest_rotation * formats::axis_angle({0, 1, 0}, 0.5);
  const auto rest = trainer::character_channels(skeleton, motion, 0);
  for (double v : rest) CHECK(v == Approx(0).margin(1e-12));
  const auto turned = trainer::character_channels(skeleton, motion, 1);
  CHECK(turned[3] == Approx(0).margin(1e-12));
  CHECK(turned[4] == Approx(0.5).margin(1e-12));
  CHECK(turned[5] == Approx(0).margin(1e-12));
  CHECK(trainer::character_channel_name(skeleton, 1, 2) == "Head.z");
  CHECK(trainer::character_axis("y") == 1);
  CHECK(trainer::character_axis("w") == -1);
}

TEST_CASE("character channels: a motion of another skeleton or a missing frame is refused") {
  const formats::Skeleton skeleton = two_joints();
  formats::Motion motion = formats::Motion::rest_pose(skeleton, 2, 30);
  CHECK_THROWS_AS(trainer::character_channels(skeleton, motion, 2), std::invalid_argument);
  formats::Skeleton bigger = skeleton;
  bigger.joints.push_back({"Bulb", 1, {0, 10, 0}, {}});
  CHECK_THROWS_AS(trainer::character_channels(bigger, motion, 0), std::invalid_argument);
}
