// to_character / from_character: Euler channels to quaternions and millimetres, checked by
// hand-computed forward kinematics (the trainer's FK), and back.
#include <catch2/catch.hpp>

#include "bvh/bvh.h"
#include "bvh_test_support.h"
#include "skeleton/forward_kinematics.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::fixture;
using puppet::trainer::forward_kinematics;

namespace {

void require_near(const Eigen::Vector3d& p, const Vec3& expected, double tolerance = 1e-9) {
  INFO("got (" << p.x() << ", " << p.y() << ", " << p.z() << "), expected (" << expected.x << ", "
               << expected.y << ", " << expected.z << ")");
  REQUIRE(std::fabs(p.x() - expected.x) <= tolerance);
  REQUIRE(std::fabs(p.y() - expected.y) <= tolerance);
  REQUIRE(std::fabs(p.z() - expected.z) <= tolerance);
}

// Every joint of every frame at the same place (mm) and with the same world rotation.
void require_same_poses(const Skeleton& sa, const Motion& a, const Skeleton& sb, const Motion& b,
                        double mm, double radians) {
  REQUIRE(a.frame_count() == b.frame_count());
  for (std::size_t f = 0; f < a.frame_count(); ++f) {
    const auto pa = forward_kinematics(sa, a, f);
    const auto pb = forward_kinematics(sb, b, f);
    for (std::size_t j = 0; j < sa.size(); ++j) {
      if (sa.joints[j].is_end_site) continue;  // named by the reader, checked by position below
      const int k = sb.find(sa.joints[j].name);
      INFO("frame " << f << " joint " << sa.joints[j].name);
      REQUIRE(k >= 0);
      REQUIRE((pa.position[j] - pb.position[k]).norm() <= mm);
      REQUIRE(pa.rotation[j].angularDistance(pb.rotation[k]) <= radians);
    }
  }
}

}  // namespace

TEST_CASE("bvh convert: rotations multiply in channel order, positions replace offsets") {
  const BvhFile f = read_bvh(fixture("bvh/chain_unusual_order.bvh"));
  const Character c = to_character(f, "clip");
  REQUIRE(c.clips.size() == 1);
  const Motion& m = c.clips[0];
  CHECK(m.name == "clip");
  CHECK(m.fps == Approx(25));
  REQUIRE(m.frame_count() == 3);
  REQUIRE(m.joint_count == 4);
  // Frame 1 is the rest pose: the offsets themselves.
  const auto rest = forward_kinematics(c.skeleton, m, 0);
  require_near(rest.position[3], {100, 100, 50});
  // Frame 2 (worked by hand): the root at (1, 2, 3) cm turned Ry(90); Mid turned Rx(90);
  // Tip's "Yrotation Xrotation" is Ry(90) * Rx(90), not Rx * Ry.
  CHECK(m.translation(1, 0) == Vec3{10, 20, 30});
  CHECK(m.translation(1, 1) == Vec3{0, 100, 0});  // no position channels: the offset
  const auto pose = forward_kinematics(c.skeleton, m, 1);
  require_near(pose.position[1], {10, 120, 30});
  require_near(pose.position[2], {10, 120, -70});
  require_near(pose.position[3], {-40, 120, -70});
  // Euler decomposition in the file's order gives the file's angles back.
  const auto tip = to_euler_degrees({1, 0, 2}, m.rotation(2, 2));  // Y X, and Z = 0
  CHECK(tip[0] == Approx(-30));
  CHECK(tip[1] == Approx(15.125));
  CHECK(tip[2] == Approx(0).margin(1e-9));
}

TEST_CASE("bvh convert: partial position channels replace only their components") {
  BvhFile f = read_bvh(fixture("bvh/two_roots.bvh"));
  f.channels[0] = {BvhChannel::Yposition, BvhChannel::Zrotation, BvhChannel::Xrotation};
  const Motion m = to_character(f, "partial").clips[0];
  CHECK(m.translation(0, 0) == Vec3{0, 10, 0});  // Y from the channel (1 cm), X and Z offset
  CHECK(m.translation(1, 2) == Vec3{50, 0, 0});  // the second root keeps its offset
}

TEST_CASE("bvh convert: from_character gives the documented channels and round-trips") {
  const BvhFile original = read_bvh(fixture("bvh/six_channel.bvh"));
  const Character c = to_character(original, "clip");
  const BvhFile back = from_character(c.skeleton, c.clips[0], {original.scale_to_mm});
  using C = BvhChannel;
  const std::vector<C> six{C::Xposition, C::Yposition, C::Zposition,
                           C::Zrotation, C::Xrotation, C::Yrotation};
  const std::vector<C> three{C::Zrotation, C::Xrotation, C::Yrotation};
  CHECK(back.channels[0] == six);   // root
  CHECK(back.channels[1] == six);   // Arm's translation moves
  CHECK(back.channels[2].empty());  // End Sites
  CHECK(back.channels[3].empty());
  CHECK(back.channels[4] == three);  // Arm_End: CHANNELS 0 in the file, fixed offset
  CHECK(back.frame_time_s == original.frame_time_s);
  const BvhFile written = puppet::test::round_trip(back, 6);
  const Character again = to_character(written, "clip");
  require_same_poses(c.skeleton, c.clips[0], again.skeleton, again.clips[0], 1e-4, 1e-6);
}

TEST_CASE("bvh convert: rest rotations are baked, joints reordered depth-first, names fixed") {
  // A skeleton in breadth-first order with rest rotations and an awkward name, as a glTF
  // reader might give it.
  Skeleton s;
  s.name = "rig";
  s.joints = {{"root", -1, {0, 0, 0}, axis_angle({0, 1, 0}, 0.5), false},
              {"left leg", 0, {100, 0, 0}, axis_angle({1, 0, 0}, -0.3), false},
              {"tail\tbase", 0, {0, 0, -80}, axis_angle({0, 0, 1}, 0.7), false},
              {"foot", 1, {0, -200, 0}, Quat(), false},
              {"tip", 2, {0, 0, -50}, axis_angle({1, 0, 0}, 0.2), true}};
  Motion m = Motion::rest_pose(s, 4, 60);
  for (std::size_t f = 0; f < 4; ++f) {
    m.translation(f, 0) = {f * 10.0, 500, f * -3.0};
    m.rotation(f, 1) = m.rotation(f, 1) * axis_angle({0, 0, 1}, 0.1 * f);
    m.translation(f, 2) = {0, f * 1.0, -80};  // a stretching tail: position channels
  }
  const BvhFile b = from_character(s, m, {1000});
  std::vector<std::string> names;
  for (const auto& j : b.skeleton.joints) names.push_back(j.name);
  // The End Site "tip" is named as the reader will name it.
  CHECK(names ==
        std::vector<std::string>{"root", "left leg", "foot", "tail base", "tail base_End"});
  CHECK(b.skeleton.joints[3].parent == 0);
  CHECK(b.channels[1].size() == 3);
  CHECK(b.channels[3].size() == 6);
  CHECK(b.channels[4].empty());
  for (const auto& j : b.skeleton.joints) CHECK(j.rest_rotation == Quat());
  const BvhFile written = puppet::test::round_trip(b, 6);
  CHECK(written.frame_time_s == Approx(1.0 / 60));
  const Character c = to_character(written, "clip");
  Skeleton renamed = s;
  renamed.joints[2].name = "tail base";
  require_same_poses(renamed, m, c.skeleton, c.clips[0], 1e-3, 1e-6);
  // The End Site comes back at the same place under its reader-given name.
  const auto pa = forward_kinematics(s, m, 3);
  const auto pb = forward_kinematics(c.skeleton, c.clips[0], 3);
  CHECK((pa.position[4] - pb.position[c.skeleton.find("tail base_End")]).norm() < 1e-3);
}

TEST_CASE("bvh convert: mismatched motions and bad options are refused") {
  const BvhFile f = read_bvh(fixture("bvh/chain_unusual_order.bvh"));
  const Character c = to_character(f, "clip");
  Motion m = c.clips[0];
  m.joint_count = 3;
  CHECK_THROWS_AS(from_character(c.skeleton, m), std::invalid_argument);
  m = c.clips[0];
  m.translations.pop_back();
  CHECK_THROWS_AS(from_character(c.skeleton, m), std::invalid_argument);
  m = c.clips[0];
  m.fps = 0;
  CHECK_THROWS_AS(from_character(c.skeleton, m), std::invalid_argument);
  CHECK_THROWS_AS(from_character(c.skeleton, c.clips[0], {0}), std::invalid_argument);
  BvhFile broken = f;
  broken.values.pop_back();
  CHECK_THROWS_AS(to_character(broken, "x"), std::invalid_argument);
}
