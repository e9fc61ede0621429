#include <catch2/catch.hpp>

#include "model/world_pose.h"
#include "skeleton/eigen_view.h"
#include "skeleton/forward_kinematics.h"

using namespace puppet;
using formats::Joint;
using formats::Quat;
using formats::Vec3;

static formats::Skeleton arm() {
  formats::Skeleton s;
  s.name = "arm";
  s.joints = {Joint{"root", -1, {0, 1000, 0}, {}}, Joint{"shoulder", 0, {100, 0, 0}, {}},
              Joint{"elbow", 1, {300, 0, 0}, {}}, Joint{"hand", 2, {250, 0, 0}, {}}};
  return s;
}

TEST_CASE("rest pose sums offsets along the chain") {
  trainer::Pose p = trainer::rest_pose(arm());
  CHECK(p.position[3].isApprox(Eigen::Vector3d(650, 1000, 0)));
}

TEST_CASE("a rotation at the shoulder swings everything below it") {
  formats::Skeleton s = arm();
  formats::Motion m = formats::Motion::rest_pose(s, 2, 30);
  // Frame 1: shoulder rotated +90 degrees about Z: the arm points up (+Y).
  m.rotation(1, 1) = formats::axis_angle({0, 0, 1}, formats::kPi / 2);
  m.translation(1, 0) = {10, 1000, 20};
  trainer::Pose p0 = trainer::forward_kinematics(s, m, 0);
  trainer::Pose p1 = trainer::forward_kinematics(s, m, 1);
  CHECK(p0.position[3].isApprox(Eigen::Vector3d(650, 1000, 0)));
  CHECK((p1.position[1] - Eigen::Vector3d(110, 1000, 20)).norm() < 1e-9);
  CHECK((p1.position[3] - Eigen::Vector3d(110, 1550, 20)).norm() < 1e-9);
  CHECK(p1.rotation[3].isApprox(trainer::to_eigen(m.rotation(1, 1))));
  CHECK_THROWS_AS(trainer::forward_kinematics(s, m, 2), std::out_of_range);
}

// puppet-run draws clips with formats' own chain (no Eigen there): it must place every joint
// where the trainer's does, on a clip that rotates and moves every joint.
TEST_CASE("formats::world_pose is the trainer's chain without Eigen") {
  formats::Skeleton s = arm();
  s.joints[2].rest_rotation = formats::axis_angle({0, 1, 0}, 0.3);
  formats::Motion m = formats::Motion::rest_pose(s, 5, 30);
  for (std::size_t f = 0; f < 5; ++f) {
    const double a = 0.2 + 0.35 * static_cast<double>(f);
    m.translation(f, 0) = {5.0 * static_cast<double>(f), 1000, -3};
    for (std::size_t j = 0; j < s.size(); ++j) {
      const Vec3 axis = formats::rotate(formats::axis_angle({1, 0, 0}, a), {0, 0.6, 0.8});
      m.rotation(f, j) = formats::axis_angle(axis, a * static_cast<double>(j + 1));
    }
    const trainer::Pose expected = trainer::forward_kinematics(s, m, f);
    const formats::WorldPose got = formats::world_pose(s, m, f);
    REQUIRE(got.position.size() == s.size());
    REQUIRE(got.rotation.size() == s.size());
    for (std::size_t j = 0; j < s.size(); ++j) {
      INFO("frame " << f << " joint " << j);
      CHECK((trainer::to_eigen(got.position[j]) - expected.position[j]).norm() < 1e-9);
      CHECK(trainer::to_eigen(got.rotation[j]).angularDistance(expected.rotation[j]) < 1e-9);
    }
  }
  CHECK_THROWS_AS(formats::world_pose(s, m, 5), std::out_of_range);
  formats::Motion other = m;
  other.joint_count = 3;
  CHECK_THROWS_AS(formats::world_pose(s, other, 0), std::invalid_argument);
}
