#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "fit/torso_frame.h"
#include "fit/user_angles.h"
#include "fit_fixtures.h"
#include "model/joint_sets.h"

using namespace puppet;
using trainer::user_bones;
using trainer::user_channels;
namespace kv1 = formats::kv1;

static Eigen::Matrix3d turn(const Eigen::Vector3d& axis, double radians) {
  return Eigen::AngleAxisd(radians, axis.normalized()).toRotationMatrix();
}

static double channel(const trainer::UserChannels& c, const char* name) {
  const int i = trainer::find_user_channel(name);
  REQUIRE(i >= 0);
  return c[static_cast<std::size_t>(i)];
}

TEST_CASE("user channels: 60 stable names, three per bone and three for the root") {
  CHECK(trainer::kUserChannelCount == 60);
  CHECK(std::string(trainer::user_channel_name(0)) == "HipCenter.lean_forward");
  CHECK(std::string(trainer::user_channel_name(2)) == "HipCenter.heading");
  CHECK(std::string(trainer::user_channel_name(3)) == "Spine.swing_a");
  CHECK(std::string(trainer::user_channel_name(58)) == "FootRight.swing_b");
  CHECK(std::string(trainer::user_channel_name(59)) == "FootRight.swing");
  CHECK(trainer::find_user_channel("ElbowLeft.swing_b") ==
        trainer::user_channels_of_joint(kv1::ElbowLeft)[1]);
  CHECK(trainer::find_user_channel("Elbow.swing_b") == -1);
  for (int c = 0; c < trainer::kUserChannelCount; ++c) {
    CHECK(trainer::find_user_channel(trainer::user_channel_name(c)) == c);
    const auto of_joint = trainer::user_channels_of_joint(trainer::user_channel_joint(c));
    CHECK(std::find(of_joint.begin(), of_joint.end(), c) != of_joint.end());
  }
  CHECK(trainer::user_channels_of_joint(kv1::HipCenter).size() == 3);
  CHECK_THROWS_AS(trainer::user_channel_name(60), std::invalid_argument);
  // The forearm reads the wrist, the elbow, the shoulder (its frame) and the torso joints.
  const std::uint32_t read =
      trainer::user_channel_joints(trainer::find_user_channel("WristLeft.swing_a"));
  CHECK((read & (1u << kv1::ShoulderLeft)) != 0);
  CHECK((read & (1u << kv1::HipRight)) != 0);
  CHECK((read & (1u << kv1::HandLeft)) == 0);
}

TEST_CASE("user channels: the references are unit, the bases orthonormal and right-handed") {
  for (int j = 0; j < kv1::Count; ++j) {
    const trainer::SwingBasis& s = user_bones()[static_cast<std::size_t>(j)].reference;
    CHECK(s.r.norm() == Approx(1).margin(1e-12));
    CHECK(s.a.norm() == Approx(1).margin(1e-12));
    CHECK(s.r.dot(s.a) == Approx(0).margin(1e-12));
    CHECK((s.a.cross(s.b) - s.r).norm() == Approx(0).margin(1e-12));
  }
  // Bones hanging from trunk joints are read in the torso frame; the rest in their parent's.
  CHECK(user_bones()[kv1::ShoulderLeft].torso_parent);
  CHECK(user_bones()[kv1::HipRight].torso_parent);
  CHECK(!user_bones()[kv1::ElbowLeft].torso_parent);
  // The upper arm hangs down and out to the left: in torso coordinates (l, u, f) it has a
  // positive l and a negative u component.
  const Eigen::Vector3d arm = user_bones()[kv1::ElbowLeft].reference.r;
  CHECK(arm.x() > 0.1);
  CHECK(arm.y() < -0.9);
}

TEST_CASE("user channels: the canonical rest pose gives all zero") {
  const auto c = user_channels(test::frame_of(test::rest_positions()));
  for (double v : c) CHECK(v == Approx(0).margin(1e-12));
}

TEST_CASE("user channels: a known swing of one bone reads back on its basis") {
  // Turning the left forearm about an axis perpendicular to its reference, by a known angle:
  // the swing is exactly that rotation, so (swing_a, swing_b) = angle (axis.a, axis.b).
  const trainer::SwingBasis& ref = user_bones()[kv1::WristLeft].reference;
  for (double phi : {0.0, 0.7, 2.0, -2.5}) {
    for (double angle : {0.1, 0.9, 2.4}) {
      std::vector<Eigen::Vector3d> p = test::rest_positions();
      const Eigen::Vector3d local_axis = std::cos(phi) * ref.a + std::sin(phi) * ref.b;
      // The forearm is read in the upper arm's frame, which at rest is the torso frame.
      test::rotate_below(p, kv1::ElbowLeft, turn(test::rest_torso() * local_axis, angle));
      const auto c = user_channels(test::frame_of(p));
      CHECK(channel(c, "WristLeft.swing_a") == Approx(angle * std::cos(phi)).margin(1e-9));
      CHECK(channel(c, "WristLeft.swing_b") == Approx(angle * std::sin(phi)).margin(1e-9));
      // The hand turned with it: its bone keeps its place in the carried frame.
      CHECK(channel(c, "HandLeft.swing_a") == Approx(0).margin(1e-9));
      CHECK(channel(c, "HandLeft.swing_b") == Approx(0).margin(1e-9));
      CHECK(channel(c, "ElbowLeft.swing_a") == Approx(0).margin(1e-12));
      CHECK(channel(c, "HipCenter.heading") == Approx(0).margin(1e-12));
    }
  }
}

TEST_CASE("user channels: a child bone reads relative to its swung parent") {
  // Swing the upper arm by 0.8 rad about its basis' a axis, then the forearm further by 0.3
  // rad about the same axis carried along: the forearm reads 0.3 on swing_a, not 1.1.
  const trainer::SwingBasis& upper = user_bones()[kv1::ElbowLeft].reference;
  const trainer::SwingBasis& fore = user_bones()[kv1::WristLeft].reference;
  REQUIRE(std::abs(fore.a.dot(fore.r)) < 1e-12);
  std::vector<Eigen::Vector3d> p = test::rest_positions();
  const Eigen::Matrix3d first = turn(test::rest_torso() * upper.a, 0.8);
  test::rotate_below(p, kv1::ShoulderLeft, first);
  test::rotate_below(p, kv1::ElbowLeft, turn(first * test::rest_torso() * fore.a, 0.3));
  const auto c = user_channels(test::frame_of(p));
  CHECK(channel(c, "ElbowLeft.swing_a") == Approx(0.8).margin(1e-9));
  CHECK(channel(c, "ElbowLeft.swing_b") == Approx(0).margin(1e-9));
  CHECK(channel(c, "WristLeft.swing_a") == Approx(0.3).margin(1e-9));
  CHECK(channel(c, "WristLeft.swing_b") == Approx(0).margin(1e-9));
}

TEST_CASE("user channels: heading and lean of the whole body, bones unchanged") {
  const Eigen::Vector3d pelvis = test::rest_positions()[kv1::HipCenter];
  for (double heading : {0.0, 0.5, -1.2, 2.8}) {
    for (double forward : {0.0, 0.3, -0.2}) {
      for (double right : {0.0, 0.25}) {
        std::vector<Eigen::Vector3d> p = test::rest_positions();
        // Lean first (about the facing user's left -X, then about the forward -Z), then turn.
        const Eigen::Vector3d lean_axis =
            forward * -Eigen::Vector3d::UnitX() + right * -Eigen::Vector3d::UnitZ();
        const double lean = lean_axis.norm();
        const Eigen::Matrix3d tilt = lean > 0 ? turn(lean_axis, lean) : Eigen::Matrix3d::Identity();
        test::rotate_all(p, pelvis, turn(Eigen::Vector3d::UnitY(), heading) * tilt);
        const auto c = user_channels(test::frame_of(p));
        INFO("heading " << heading << " forward " << forward << " right " << right);
        CHECK(channel(c, "HipCenter.lean_forward") == Approx(forward).margin(1e-9));
        CHECK(channel(c, "HipCenter.lean_right") == Approx(right).margin(1e-9));
        CHECK(channel(c, "HipCenter.heading") == Approx(heading).margin(1e-9));
        for (int ch = 3; ch < trainer::kUserChannelCount; ++ch) {
          CHECK(c[static_cast<std::size_t>(ch)] == Approx(0).margin(1e-9));
        }
      }
    }
  }
}

TEST_CASE("user channels: the signs of the root channels as named") {
  const Eigen::Vector3d pelvis = test::rest_positions()[kv1::HipCenter];
  // Shoulders moved toward the sensor (-Z) lean forward; toward +X (the user's right) lean
  // right; the left shoulder moved toward the sensor turns the user to the right, which is
  // a negative rotation about +Y.
  std::vector<Eigen::Vector3d> p = test::rest_positions();
  test::rotate_all(p, pelvis, turn(Eigen::Vector3d::UnitX(), -0.2));
  CHECK(p[kv1::ShoulderCenter].z() < 0);
  CHECK(channel(user_channels(test::frame_of(p)), "HipCenter.lean_forward") > 0.19);
  p = test::rest_positions();
  test::rotate_all(p, pelvis, turn(Eigen::Vector3d::UnitZ(), -0.2));
  CHECK(p[kv1::ShoulderCenter].x() > 0);
  CHECK(channel(user_channels(test::frame_of(p)), "HipCenter.lean_right") > 0.19);
  p = test::rest_positions();
  test::rotate_all(p, pelvis, turn(Eigen::Vector3d::UnitY(), -0.3));
  CHECK(p[kv1::ShoulderLeft].z() < 0);
  CHECK(channel(user_channels(test::frame_of(p)), "HipCenter.heading") == Approx(-0.3));
}

TEST_CASE("user channels: continuous along smooth motions through the rest pose") {
  // Every bone and the torso move at once, all passing the rest pose at t = 0, no bone
  // turning by more than 1 rad (far from the swing's singular direction -r). Per step each
  // rotation grows by at most 0.005 rad; a channel also moves with its ancestors' twist, so
  // a few times that is smooth, while a flip near the rest pose would be a jump of order pi.
  const int steps = 400;
  trainer::UserChannels previous{};
  double largest = 0;
  for (int i = 0; i <= steps; ++i) {
    const double t = -1.0 + 2.0 * i / steps;
    std::vector<Eigen::Vector3d> p = test::rest_positions();
    for (int j = kv1::Count - 1; j >= 1; --j) {
      const int parent = formats::kinect_v1().parents[static_cast<std::size_t>(j)];
      // Each bone its own axis and rate, the axis passing through its reference direction's
      // neighbourhood so that the path crosses near and exactly through r.
      const Eigen::Vector3d axis(std::sin(j * 1.3), std::cos(j * 0.7), std::sin(j * 2.1 + 1));
      test::rotate_below(p, parent, turn(axis, 0.5 * t * (1 + 0.05 * j)));
    }
    test::rotate_all(
        p, p[kv1::HipCenter],
        turn(Eigen::Vector3d::UnitY(), 0.6 * t) * turn(Eigen::Vector3d(1, 0, 1), 0.2 * t));
    const auto c = user_channels(test::frame_of(p));
    if (i > 0) {
      for (int ch = 0; ch < trainer::kUserChannelCount; ++ch) {
        largest = std::max(largest, std::abs(c[static_cast<std::size_t>(ch)] -
                                             previous[static_cast<std::size_t>(ch)]));
      }
    }
    if (i == steps / 2) {
      for (double v : c) CHECK(v == Approx(0).margin(1e-12));
    }
    previous = c;
  }
  INFO("largest step " << largest);
  CHECK(largest < 0.05);
}

TEST_CASE("user channels: degenerate frames have defined values") {
  SECTION("every joint at one point (a lost user): the rest frame, all zero") {
    const auto c = user_channels(test::frame_of(std::vector<Eigen::Vector3d>(20, {5, 5, 5})));
    for (double v : c) CHECK(v == 0);
  }
  SECTION("a zero-length forearm reads zero, and the hand is read in the upper arm's frame") {
    std::vector<Eigen::Vector3d> p = test::rest_positions();
    const Eigen::Vector3d shift = p[kv1::ElbowLeft] - p[kv1::WristLeft];
    p[kv1::WristLeft] += shift;
    p[kv1::HandLeft] += shift;
    const auto c = user_channels(test::frame_of(p));
    CHECK(channel(c, "WristLeft.swing_a") == 0);
    CHECK(channel(c, "WristLeft.swing_b") == 0);
    // The hand bone keeps its rest direction, in the same (torso) frame.
    CHECK(channel(c, "HandLeft.swing_a") == Approx(0).margin(1e-12));
  }
  SECTION("a bone pointing exactly against its reference: half a turn about a") {
    std::vector<Eigen::Vector3d> p = test::rest_positions();
    p[kv1::HandLeft] = p[kv1::WristLeft] - (p[kv1::HandLeft] - p[kv1::WristLeft]);
    const auto c = user_channels(test::frame_of(p));
    CHECK(channel(c, "HandLeft.swing_a") == Approx(formats::kPi));
    CHECK(channel(c, "HandLeft.swing_b") == Approx(0).margin(1e-9));
  }
  SECTION("shoulders and hips on the trunk's line: the lateral axis falls back to -X") {
    std::vector<Eigen::Vector3d> p = test::rest_positions();
    for (int j : {kv1::ShoulderLeft, kv1::ShoulderRight, kv1::HipLeft, kv1::HipRight}) {
      p[static_cast<std::size_t>(j)].x() = 0;
    }
    const trainer::TorsoFrame torso = trainer::torso_frame(test::frame_of(p).position_mm);
    CHECK(torso.lateral_fallback);
    CHECK(!torso.up_fallback);
    CHECK((torso.axes - test::rest_torso()).norm() == Approx(0).margin(1e-12));
  }
  SECTION("a frame that is not Kinect v1 is refused") {
    formats::UserFrame frame = test::frame_of(test::rest_positions());
    frame.position_mm.pop_back();
    CHECK_THROWS_AS(user_channels(frame), std::invalid_argument);
  }
}
