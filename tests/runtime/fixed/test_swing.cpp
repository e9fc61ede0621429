// The swing (minimal rotation between two directions) against a long double reference,
// from the zero angle to the half turn, with the error's growth near the half turn (where
// the axis is ill-conditioned by nature) measured as well.
#include <catch2/catch.hpp>

#include <cmath>

#include "error_stats.h"
#include "fixed/rotate.h"
#include "fixed/swing.h"
#include "random_inputs.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

constexpr long double kQ28 = 268435456.0L;

struct SwingErrors {
  WorstError up_to_quarter{"swing_rotvec, angle <= pi/2 (LSB of q28)"};
  WorstError up_to_3rad{"swing_rotvec, angle in (pi/2, 3] (LSB of q28)"};
  WorstError near_half_turn{"swing_rotvec, angle in (3, pi) (LSB of q28)"};
  WorstError quat_maps{"rotate(swing_quat(f, t), f) - t |f| / |t| (LSB of q30)"};

  void check(Vec3Q30 f, Vec3Q30 t) {
    const Swing swing = swing_rotvec(f, t);
    long double a[3] = {static_cast<long double>(f.x), static_cast<long double>(f.y),
                        static_cast<long double>(f.z)};
    long double b[3] = {static_cast<long double>(t.x), static_cast<long double>(t.y),
                        static_cast<long double>(t.z)};
    const long double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const long double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    for (int i = 0; i < 3; ++i) a[i] /= la, b[i] /= lb;
    const long double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                              a[0] * b[1] - a[1] * b[0]};
    const long double s = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const long double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const long double angle = std::atan2(s, cosine);
    REQUIRE(swing.axis_defined);
    const std::initializer_list<long long> input = {f.x, f.y, f.z, t.x, t.y, t.z};
    const int32_t got[3] = {swing.rotvec.x, swing.rotvec.y, swing.rotvec.z};
    for (int i = 0; i < 3; ++i) {
      const double e = static_cast<double>((s == 0 ? 0 : angle * c[i] / s * kQ28) - got[i]);
      if (angle <= M_PI / 2)
        up_to_quarter.add(e, input);
      else if (angle <= 3.0)
        up_to_3rad.add(e, input);
      else
        near_half_turn.add(e, input);
    }
    // The rotation keeps |f|: it maps f onto t's direction at f's length.
    const Vec3Q30 mapped = quat_rotate_q30(swing_quat(f, t), f);
    quat_maps.add(static_cast<double>(b[0] * la - mapped.x), input);
    quat_maps.add(static_cast<double>(b[1] * la - mapped.y), input);
    quat_maps.add(static_cast<double>(b[2] * la - mapped.z), input);
  }
};

// A unit `to` at `angle` from the unit `from`, rounded to q30.
Vec3Q30 at_angle(RandomInputs& in, Vec3Q30 from, double angle) {
  const double f[3] = {from.x / 1073741824.0, from.y / 1073741824.0, from.z / 1073741824.0};
  // A direction perpendicular to f: a random vector minus its component along f.
  const Vec3Q30 r = in.unit_vec3();
  double p[3] = {r.x / 1073741824.0, r.y / 1073741824.0, r.z / 1073741824.0};
  const double along = p[0] * f[0] + p[1] * f[1] + p[2] * f[2];
  double length = 0;
  for (int i = 0; i < 3; ++i) p[i] -= along * f[i], length += p[i] * p[i];
  length = std::sqrt(length);
  Vec3Q30 out{};
  int32_t* o[3] = {&out.x, &out.y, &out.z};
  for (int i = 0; i < 3; ++i) {
    *o[i] = RandomInputs::to_q30(std::cos(angle) * f[i] + std::sin(angle) * p[i] / length);
  }
  return out;
}

}  // namespace

TEST_CASE("swing_rotvec is within its bounds from the zero angle to the half turn") {
  RandomInputs in(101);
  SwingErrors errors;
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const Vec3Q30 f = in.unit_vec3();
    switch (i % 3) {
      case 0:
        errors.check(f, in.unit_vec3());
        break;
      case 1:  // small angles, down to a few LSB
        errors.check(f, at_angle(in, f, std::pow(10.0, in.uniform(-9.5, 0))));
        break;
      default:  // toward the half turn
        errors.check(f, at_angle(in, f, M_PI - std::pow(10.0, in.uniform(-6, 0))));
    }
  }
  errors.up_to_quarter.print();
  errors.up_to_3rad.print();
  errors.near_half_turn.print();
  errors.quat_maps.print();
  // The bound: 0.5 (final rounding) + 0.125 (the angle rounded to Q30) + 0.03 (|c| rounded
  // in the atan2) + angle * 1.37 * 2^-30 rad (the axis: c rounded to 31 bits, each
  // component by 0.5, and |c| by 0.5), which is 0.54 LSB at pi/2 and 1.08 at pi.
  REQUIRE(errors.up_to_quarter.worst() <= 1.2);
  REQUIRE(errors.up_to_3rad.worst() <= 1.69);
  REQUIRE(errors.near_half_turn.worst() <= 1.74);
  // The composition: the swing's 1.74 LSB of q28 moves f by up to 7 LSB of q30, the exp
  // map's 3 LSB per component by up to 2 * 2 * 3, and the rotation rounds once more.
  REQUIRE(errors.quat_maps.worst() <= 20.0);
}

TEST_CASE("swing_rotvec: same, opposite and zero directions") {
  RandomInputs in(102);
  for (int i = 0; i < puppet::test::random_trials(100000); ++i) {
    const Vec3Q30 f = in.unit_vec3();
    const Swing same = swing_rotvec(f, f);
    REQUIRE(same.axis_defined);
    REQUIRE((same.rotvec.x == 0 && same.rotvec.y == 0 && same.rotvec.z == 0));
    // Exactly opposite: pi about an axis perpendicular to f, flagged.
    const Swing opposite = swing_rotvec(f, {-f.x, -f.y, -f.z});
    REQUIRE_FALSE(opposite.axis_defined);
    const long double rx = opposite.rotvec.x, ry = opposite.rotvec.y, rz = opposite.rotvec.z;
    REQUIRE(std::fabs(std::sqrt(rx * rx + ry * ry + rz * rz) - M_PI * kQ28) <= 2.0L);
    REQUIRE(std::fabs(rx * f.x + ry * f.y + rz * f.z) / kQ30One <= 2.0L);
  }
  const Swing zero = swing_rotvec({0, 0, 0}, {kQ30One, 0, 0});
  REQUIRE_FALSE(zero.axis_defined);
  REQUIRE((zero.rotvec.x == 0 && zero.rotvec.y == 0 && zero.rotvec.z == 0));
  // +y to +x: a quarter turn about -z.
  const Swing quarter = swing_rotvec({0, kQ30One, 0}, {kQ30One, 0, 0});
  REQUIRE((quarter.rotvec.x == 0 && quarter.rotvec.y == 0 && quarter.rotvec.z == -421657428));
}
