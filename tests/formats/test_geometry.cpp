#include <catch2/catch.hpp>

#include <random>

#include "model/geometry.h"

using namespace puppet::formats;

static void check_same_rotation(const Quat& a, const Quat& b) {
  CHECK(angle_between(a, b) < 1e-9);
}

TEST_CASE("rotate agrees with the matrix and with composition") {
  Quat q = normalized({0.3, -0.5, 0.7, 0.2});
  Vec3 v{1, 2, 3};
  Mat3 m = to_matrix(q);
  Vec3 r = rotate(q, v);
  for (int i = 0; i < 3; ++i) CHECK(r[i] == Approx(m[i][0] * 1 + m[i][1] * 2 + m[i][2] * 3));
  Quat p = normalized({0.9, 0.1, 0.0, -0.4});
  Vec3 a = rotate(p * q, v), b = rotate(p, rotate(q, v));
  CHECK(norm(a - b) < 1e-12);
  check_same_rotation(from_matrix(m), q);
}

TEST_CASE("axis rotations follow the right-hand rule") {
  Vec3 x{1, 0, 0};
  Vec3 y = rotate(axis_angle({0, 0, 1}, kPi / 2), x);
  CHECK(y.y == Approx(1));
  CHECK(std::fabs(y.x) < 1e-12);
}

TEST_CASE("Euler round trip in all six orders, including gimbal lock") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-179, 179), mid(-89, 89);
  const AxisOrder orders[] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const AxisOrder& order : orders) {
    for (int trial = 0; trial < 200; ++trial) {
      std::array<double, 3> e{angle(rng), mid(rng), angle(rng)};
      Quat q = from_euler_degrees(order, e);
      auto back = to_euler_degrees(order, q);
      for (int i = 0; i < 3; ++i) CHECK(back[i] == Approx(e[i]).margin(1e-7));
    }
    for (double beta : {90.0, -90.0}) {
      Quat q = from_euler_degrees(order, {30, beta, 0});
      check_same_rotation(from_euler_degrees(order, to_euler_degrees(order, q)), q);
    }
  }
}

TEST_CASE("slerp interpolates along the shortest arc") {
  Quat a{}, b = axis_angle({0, 1, 0}, 1.0);
  check_same_rotation(slerp(a, b, 0.5), axis_angle({0, 1, 0}, 0.5));
  Quat neg_b{-b.w, -b.x, -b.y, -b.z};
  check_same_rotation(slerp(a, neg_b, 0.5), axis_angle({0, 1, 0}, 0.5));
  check_same_rotation(slerp(a, b, 1.0), b);
  CHECK(normalized({0, 0, 0, 0}) == Quat{});
}
