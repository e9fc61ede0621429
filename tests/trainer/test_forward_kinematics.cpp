#include <catch2/catch.hpp>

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
