// Axis-angle, exp map and log map against long double references over their whole input
// ranges, with the zero rotation and its neighbourhood checked exactly.
#include <catch2/catch.hpp>

#include <cmath>

#include "error_stats.h"
#include "fixed/rotvec.h"
#include "random_inputs.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

constexpr long double kQ28 = 268435456.0L;

RotVecQ28 random_rotvec(RandomInputs& in) {
  if (in.bits() % 2) return {in.any_int32(), in.any_int32(), in.any_int32()};
  const int bits = 1 + static_cast<int>(in.bits() % 31);
  return {in.int_of_width(bits), in.int_of_width(bits), in.int_of_width(bits)};
}

void check_exp_map(WorstError& error, RotVecQ28 r) {
  const QuatQ30 q = quat_from_rotvec(r);
  const long double x = r.x / kQ28, y = r.y / kQ28, z = r.z / kQ28;
  const long double angle = std::sqrt(x * x + y * y + z * z);
  if (angle == 0) {
    REQUIRE((q.w == kQ30One && q.x == 0 && q.y == 0 && q.z == 0));
    return;
  }
  const long double k = std::sin(angle / 2) / angle * kQ30One;
  const std::initializer_list<long long> input = {r.x, r.y, r.z};
  error.add(static_cast<double>(std::cos(angle / 2) * kQ30One - q.w), input);
  error.add(static_cast<double>(k * x - q.x), input);
  error.add(static_cast<double>(k * y - q.y), input);
  error.add(static_cast<double>(k * z - q.z), input);
}

void check_log_map(WorstError& error, QuatQ30 q) {
  const RotVecQ28 r = quat_to_rotvec(q);
  const long double w = q.w, x = q.x, y = q.y, z = q.z;
  const long double s = std::sqrt(x * x + y * y + z * z);
  if (s == 0) {
    REQUIRE((r.x == 0 && r.y == 0 && r.z == 0));
    return;
  }
  // The shorter way round: the angle is in [0, pi], the axis flips with w's sign.
  const long double angle = 2 * std::atan2(s, std::fabs(w));
  const long double k = (w < 0 ? -1 : 1) * angle / s * kQ28;
  REQUIRE(std::abs(static_cast<long double>(r.x)) <= std::ceil(M_PI * kQ28));
  const std::initializer_list<long long> input = {q.w, q.x, q.y, q.z};
  error.add(static_cast<double>(k * x - r.x), input);
  error.add(static_cast<double>(k * y - r.y), input);
  error.add(static_cast<double>(k * z - r.z), input);
}

}  // namespace

TEST_CASE("quat_from_axis_angle is within its bound for unit axes and every angle") {
  RandomInputs in(91);
  WorstError error("quat_from_axis_angle (LSB of q30)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const Vec3Q30 axis = in.unit_vec3();
    const angle_q28_t angle = i < 1000 ? i - 500 : in.any_int32();
    const QuatQ30 q = quat_from_axis_angle(axis, angle);
    const long double half = angle / kQ28 / 2;
    const long double s = std::sin(half);
    const std::initializer_list<long long> input = {axis.x, axis.y, axis.z, angle};
    error.add(static_cast<double>(std::cos(half) * kQ30One - q.w), input);
    error.add(static_cast<double>(s * axis.x - q.x), input);
    error.add(static_cast<double>(s * axis.y - q.y), input);
    error.add(static_cast<double>(s * axis.z - q.z), input);
  }
  error.print();
  REQUIRE(error.worst() <= 1.0);
  const QuatQ30 identity = quat_from_axis_angle({0, 0, kQ30One}, 0);
  REQUIRE((identity.w == kQ30One && identity.x == 0 && identity.y == 0 && identity.z == 0));
}

TEST_CASE("quat_from_rotvec (exp map) is within its bound over the whole range") {
  RandomInputs in(92);
  WorstError error("quat_from_rotvec (LSB of q30)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i)
    check_exp_map(error, random_rotvec(in));
  for (int x = -25; x <= 25; ++x) {
    for (int y = -25; y <= 25; ++y) {
      for (int z = -25; z <= 25; ++z) check_exp_map(error, {x, y, z});
    }
  }
  const int32_t edges[] = {0, 1, -1, INT32_MAX, INT32_MIN, kPiQ28, -kPiQ28};
  for (int32_t x : edges) {
    for (int32_t y : edges) {
      for (int32_t z : edges) check_exp_map(error, {x, y, z});
    }
  }
  error.print();
  // |r| is rounded to Q28: the half angle moves by up to 2^-30 rad (1 LSB on the cosine),
  // and sin(|r|/2) / |r| by up to 2^-29 (2 LSB on the vector part), on top of 2 roundings.
  REQUIRE(error.worst() <= 3.0);
}

TEST_CASE("quat_from_rotvec is exactly (1, r / 2) near the zero rotation") {
  // For |r| < 2^14 LSB (6e-5 rad) cos(|r|/2) rounds to 1 and sin(|r|/2) / |r| to 1/2:
  // the vector part is r / 2 in q30, which is 2 r as integers. No 0/0 anywhere.
  RandomInputs in(93);
  auto check = [](RotVecQ28 r) {
    const QuatQ30 q = quat_from_rotvec(r);
    REQUIRE(q.w == kQ30One);
    REQUIRE(q.x == 2 * r.x);
    REQUIRE(q.y == 2 * r.y);
    REQUIRE(q.z == 2 * r.z);
  };
  int checked = 0;
  while (checked < puppet::test::random_trials(300000)) {
    const int bits = 1 + static_cast<int>(in.bits() % 14);
    const RotVecQ28 r = {in.int_of_width(bits), in.int_of_width(bits), in.int_of_width(bits)};
    const double length = std::sqrt(1.0 * r.x * r.x + 1.0 * r.y * r.y + 1.0 * r.z * r.z);
    if (std::lround(length) >= 16384) continue;  // |r| rounds to 2^14 or more
    check(r);
    ++checked;
  }
  for (int32_t k = -16383; k <= 16383; ++k) check({k, 0, 0});
}

TEST_CASE("quat_to_rotvec (log map) is within its bound over the whole range") {
  RandomInputs in(94);
  WorstError error("quat_to_rotvec (LSB of q28)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    switch (i % 4) {
      case 0:  // unit quaternions, both hemispheres
        check_log_map(error, in.unit_quat());
        break;
      case 1: {  // near the identity: tiny vector parts
        const int bits = 1 + static_cast<int>(in.bits() % 20);
        const int32_t w = (in.bits() % 2 ? 1 : -1) * kQ30One;
        check_log_map(error,
                      {w, in.int_of_width(bits), in.int_of_width(bits), in.int_of_width(bits)});
        break;
      }
      case 2: {  // near the half turn: tiny w
        const QuatQ30 u = in.unit_quat();
        const int bits = 1 + static_cast<int>(in.bits() % 20);
        check_log_map(error, {in.int_of_width(bits), u.x, u.y, u.z});
        break;
      }
      default:  // any scale: only the direction counts
        check_log_map(error, {in.any_int32(), in.any_int32(), in.any_int32(), in.any_int32()});
    }
  }
  const int32_t edges[] = {0, 1, -1, INT32_MAX, INT32_MIN, kQ30One};
  for (int32_t w : edges) {
    for (int32_t x : edges) {
      for (int32_t y : edges) {
        for (int32_t z : edges) check_log_map(error, {w, x, y, z});
      }
    }
  }
  error.print();
  // 0.5 (final rounding) + 0.125 (the angle rounded to Q30) + 0.39 (|v| rounded: at most
  // pi * 2^-31 rad once q is scaled so that its largest component reaches 2^30).
  REQUIRE(error.worst() <= 1.02);
  const RotVecQ28 zero = quat_to_rotvec(kQuatIdentity);
  REQUIRE((zero.x == 0 && zero.y == 0 && zero.z == 0));
  const RotVecQ28 half_turn = quat_to_rotvec({0, 0, kQ30One, 0});
  REQUIRE((half_turn.x == 0 && half_turn.y == kPiQ28 && half_turn.z == 0));
}

TEST_CASE("the log map inverts the exp map") {
  RandomInputs in(95);
  WorstError error("quat_to_rotvec(quat_from_rotvec(r)) - r, |r| < pi - 1e-3 (LSB of q28)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const Vec3Q30 axis = in.unit_vec3();
    const long double angle = std::pow(10.0L, in.uniform(-8, std::log10(M_PI - 1e-3)));
    const RotVecQ28 r = {static_cast<int32_t>(std::lround(axis.x * angle / 4)),
                         static_cast<int32_t>(std::lround(axis.y * angle / 4)),
                         static_cast<int32_t>(std::lround(axis.z * angle / 4))};
    const RotVecQ28 back = quat_to_rotvec(quat_from_rotvec(r));
    const std::initializer_list<long long> input = {r.x, r.y, r.z};
    error.add(back.x - r.x, input);
    error.add(back.y - r.y, input);
    error.add(back.z - r.z, input);
  }
  error.print();
  // The exp map's 3 LSB of q30 per component turn the rotation by up to 2 * 2 * 3 LSB of
  // q30, 3 LSB of q28; the log map adds its 1.02.
  REQUIRE(error.worst() <= 4.02);
}
