// Quaternion multiply (exact rounding against 128-bit integers, and against double for
// unit inputs), conjugate, normalise (against double, at every scale) and nlerp (against a
// double nlerp of the same inputs).
#include <catch2/catch.hpp>

#include <cmath>

#include "error_stats.h"
#include "exact.h"
#include "fixed/quat.h"
#include "random_inputs.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

void to_array(QuatQ30 q, long double out[4]) {
  out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z;
}

// Error of `got` against the unit quaternion along `direction` (any scale), in LSB.
void add_unit_error(WorstError& e, const long double direction[4], QuatQ30 got,
                    std::initializer_list<long long> input) {
  long double length = 0;
  for (int i = 0; i < 4; ++i) length += direction[i] * direction[i];
  const long double scale = kQ30One / std::sqrt(length);
  long double g[4];
  to_array(got, g);
  for (int i = 0; i < 4; ++i) e.add(static_cast<double>(direction[i] * scale - g[i]), input);
}

}  // namespace

TEST_CASE("quat_multiply is the Hamilton product, each component rounded once") {
  RandomInputs in(71);
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const QuatQ30 a = {in.any_int32(), in.any_int32(), in.any_int32(), in.any_int32()};
    const QuatQ30 b = {in.any_int32(), in.any_int32(), in.any_int32(), in.any_int32()};
    const QuatQ30 p = quat_multiply(a, b);
    const int128 w = int128{a.w} * b.w - int128{a.x} * b.x - int128{a.y} * b.y - int128{a.z} * b.z;
    const int128 x = int128{a.w} * b.x + int128{a.x} * b.w + int128{a.y} * b.z - int128{a.z} * b.y;
    const int128 y = int128{a.w} * b.y - int128{a.x} * b.z + int128{a.y} * b.w + int128{a.z} * b.x;
    const int128 z = int128{a.w} * b.z + int128{a.x} * b.y - int128{a.y} * b.x + int128{a.z} * b.w;
    REQUIRE(p.w == clamp_to_int32(round_shift(w, 30)));
    REQUIRE(p.x == clamp_to_int32(round_shift(x, 30)));
    REQUIRE(p.y == clamp_to_int32(round_shift(y, 30)));
    REQUIRE(p.z == clamp_to_int32(round_shift(z, 30)));
  }
  // The Hamilton sign convention: qz * qx (a quarter turn about x, then one about z) is
  // (1, 1, 1, 1) / 2. test_rotate.cpp checks that it applies qx first.
  const int32_t h = RandomInputs::to_q30(std::sqrt(0.5));
  const QuatQ30 qx = {h, h, 0, 0}, qz = {h, 0, 0, h};
  const QuatQ30 p = quat_multiply(qz, qx);  // (1/2)(1, 1, 1, 1) for Hamilton
  REQUIRE(std::abs(p.w - (1 << 29)) <= 1);
  REQUIRE(std::abs(p.x - (1 << 29)) <= 1);
  REQUIRE(std::abs(p.y - (1 << 29)) <= 1);
  REQUIRE(std::abs(p.z - (1 << 29)) <= 1);
}

TEST_CASE("quat_multiply of unit quaternions is within 0.5 LSB of the double product") {
  RandomInputs in(72);
  WorstError error("quat_multiply, unit inputs (LSB of q30)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const QuatQ30 a = in.unit_quat(), b = in.unit_quat();
    const QuatQ30 p = quat_multiply(a, b);
    const double s = 1.0 / kQ30One;
    const double w = (1.0 * a.w * b.w - 1.0 * a.x * b.x - 1.0 * a.y * b.y - 1.0 * a.z * b.z) * s;
    const double x = (1.0 * a.w * b.x + 1.0 * a.x * b.w + 1.0 * a.y * b.z - 1.0 * a.z * b.y) * s;
    const double y = (1.0 * a.w * b.y - 1.0 * a.x * b.z + 1.0 * a.y * b.w + 1.0 * a.z * b.x) * s;
    const double z = (1.0 * a.w * b.z + 1.0 * a.x * b.y - 1.0 * a.y * b.x + 1.0 * a.z * b.w) * s;
    error.add(w - p.w, {a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z});
    error.add(x - p.x, {a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z});
    error.add(y - p.y, {a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z});
    error.add(z - p.z, {a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z});
  }
  error.print();
  REQUIRE(error.worst() <= 0.5);
}

TEST_CASE("quat_conjugate negates the vector part, saturating INT32_MIN") {
  const QuatQ30 c = quat_conjugate({1, 2, -3, INT32_MIN});
  REQUIRE((c.w == 1 && c.x == -2 && c.y == 3 && c.z == INT32_MAX));
}

TEST_CASE("quat_normalize is within 1 LSB at every scale; zero gives the identity") {
  RandomInputs in(73);
  WorstError error("quat_normalize (LSB of q30)");
  auto check = [&](QuatQ30 q) {
    const UnitQuat u = quat_normalize(q);
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) {
      REQUIRE_FALSE(u.valid);
      REQUIRE((u.q.w == kQ30One && u.q.x == 0 && u.q.y == 0 && u.q.z == 0));
      return;
    }
    REQUIRE(u.valid);
    long double d[4];
    to_array(q, d);
    add_unit_error(error, d, u.q, {q.w, q.x, q.y, q.z});
  };
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i)
    check({in.any_int32(), in.any_int32(), in.any_int32(), in.any_int32()});
  for (int i = 0; i < puppet::test::random_trials(200000); ++i) {
    const int bits = 1 + static_cast<int>(in.bits() % 31);
    check({in.int_of_width(bits), in.int_of_width(bits), in.int_of_width(bits),
           in.int_of_width(bits)});
  }
  for (int w = -6; w <= 6; ++w) {
    for (int x = -6; x <= 6; ++x) {
      for (int y = -6; y <= 6; ++y) {
        for (int z = -6; z <= 6; ++z) check({w, x, y, z});
      }
    }
  }
  check({INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN});  // the one sum of squares past 2^64
  check({INT32_MIN, INT32_MIN, INT32_MIN, INT32_MAX});
  REQUIRE(quat_normalize({INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN}).q.w == -(1 << 29));
  error.print();
  REQUIRE(error.worst() <= 1.0);
}

TEST_CASE("quat_nlerp follows the shorter arc and is within its bound of a double nlerp") {
  RandomInputs in(74);
  WorstError error("quat_nlerp (LSB of q30)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const QuatQ30 a = in.unit_quat(), b = in.unit_quat();
    const q30_t t = static_cast<q30_t>(in.bits() % (kQ30One + 1u));
    const QuatQ30 got = quat_nlerp(a, b, t);
    long double da[4], db[4], blend[4];
    to_array(a, da);
    to_array(b, db);
    long double dot = 0;
    for (int k = 0; k < 4; ++k) dot += da[k] * db[k];
    const long double tt = static_cast<long double>(t) / kQ30One;
    for (int k = 0; k < 4; ++k) blend[k] = (1 - tt) * da[k] + tt * (dot < 0 ? -db[k] : db[k]);
    add_unit_error(error, blend, got, {a.w, a.x, a.y, a.z, b.w, b.x, b.y, t});
  }
  error.print();
  // The blend is rounded (0.5 LSB per component, 1 LSB in length) and, on the shorter arc,
  // at least 1/sqrt(2) long, so its direction is within 1.42 LSB; normalising adds 1.
  REQUIRE(error.worst() <= 2.42);
  // Clamped t: below 0 is a, above 1 is b (normalised); opposite signs pick the short arc.
  const QuatQ30 a = {kQ30One, 0, 0, 0}, b = {0, kQ30One, 0, 0};
  REQUIRE(quat_nlerp(a, b, -5).w == kQ30One);
  REQUIRE(quat_nlerp(a, b, INT32_MAX).x == kQ30One);
  const QuatQ30 minus_a = {-kQ30One, 0, 0, 0};
  REQUIRE(quat_nlerp(a, minus_a, 1 << 29).w == kQ30One);  // -a is a's rotation: no motion
  REQUIRE(quat_nlerp({0, 0, 0, 0}, {0, 0, 0, 0}, 0).w == kQ30One);
}
