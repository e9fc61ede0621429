// dot, cross, length and normalise: the sums of products are checked for exact rounding
// against 128-bit integers, normalise against a double normalisation of the same integer
// vector, over random vectors of every magnitude, small integer grids and edges.
#include <catch2/catch.hpp>

#include <cmath>

#include "error_stats.h"
#include "exact.h"
#include "fixed/vec3.h"
#include "random_inputs.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

Vec3Q30 random_vec(RandomInputs& in) {
  return {in.any_int32(), in.any_int32(), in.any_int32()};
}

}  // namespace

TEST_CASE("dot and cross products are the exact sums, rounded once") {
  RandomInputs in(61);
  WorstError dot_error("dot_q30 vs double, unit inputs (LSB of q30)");
  WorstError cross_error("cross_q30 vs double, unit inputs (LSB of q30)");
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const Vec3Q30 a = random_vec(in), b = random_vec(in);
    const int128 dot = int128{a.x} * b.x + int128{a.y} * b.y + int128{a.z} * b.z;
    REQUIRE(dot_q30(a, b) == clamp_to_int32(round_shift(dot, 30)));
    const int128 clamped = dot > INT64_MAX ? INT64_MAX : dot < INT64_MIN ? INT64_MIN : dot;
    REQUIRE(dot_mm({a.x, a.y, a.z}, {b.x, b.y, b.z}) == clamped);
    const Vec3Q30 c = cross_q30(a, b);
    REQUIRE(c.x == clamp_to_int32(round_shift(int128{a.y} * b.z - int128{a.z} * b.y, 30)));
    REQUIRE(c.y == clamp_to_int32(round_shift(int128{a.z} * b.x - int128{a.x} * b.z, 30)));
    REQUIRE(c.z == clamp_to_int32(round_shift(int128{a.x} * b.y - int128{a.y} * b.x, 30)));
  }
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    const Vec3Q30 a = in.unit_vec3(), b = in.unit_vec3();
    const double ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z;
    const double s = 1.0 / kQ30One;
    dot_error.add((ax * bx + ay * by + az * bz) * s - dot_q30(a, b),
                  {a.x, a.y, a.z, b.x, b.y, b.z});
    const Vec3Q30 c = cross_q30(a, b);
    cross_error.add((ay * bz - az * by) * s - c.x, {a.x, a.y, a.z, b.x, b.y, b.z});
    cross_error.add((az * bx - ax * bz) * s - c.y, {a.x, a.y, a.z, b.x, b.y, b.z});
    cross_error.add((ax * by - ay * bx) * s - c.z, {a.x, a.y, a.z, b.x, b.y, b.z});
  }
  dot_error.print();
  cross_error.print();
  REQUIRE(dot_error.worst() <= 0.5);
  REQUIRE(cross_error.worst() <= 0.5);
  // Three INT32_MIN squares are 3 * 2^62: the dot saturates in mm^2 and in q30.
  const Vec3Mm m = {INT32_MIN, INT32_MIN, INT32_MIN};
  REQUIRE(dot_mm(m, m) == INT64_MAX);
  REQUIRE(dot_q30({INT32_MIN, INT32_MIN, INT32_MIN}, {INT32_MIN, INT32_MIN, INT32_MIN}) ==
          INT32_MAX);
}

TEST_CASE("lengths are correctly rounded for every int32 triple") {
  RandomInputs in(62);
  WorstError error("length_mm vs sqrt (mm)");
  auto check = [&](int32_t x, int32_t y, int32_t z) {
    const uint32_t got = length_mm({x, y, z});
    const int128 s = int128{x} * x + int128{y} * y + int128{z} * z;
    // round(sqrt(s)) = r  <=>  (2r - 1)^2 <= 4s < (2r + 1)^2
    const int128 r = got;
    REQUIRE((r == 0 || (2 * r - 1) * (2 * r - 1) <= 4 * s));
    REQUIRE((2 * r + 1) * (2 * r + 1) > 4 * s);
    error.add(std::sqrt(static_cast<long double>(s)) - got, {x, y, z});
    const uint32_t q30_length = got > INT32_MAX ? INT32_MAX : got;
    REQUIRE(length_q30({x, y, z}) == static_cast<int32_t>(q30_length));
  };
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i)
    check(in.any_int32(), in.any_int32(), in.any_int32());
  for (int32_t x = -20; x <= 20; ++x) {
    for (int32_t y = -20; y <= 20; ++y) {
      for (int32_t z = -20; z <= 20; ++z) check(x, y, z);
    }
  }
  check(INT32_MIN, INT32_MIN, INT32_MIN);
  check(INT32_MAX, INT32_MIN, INT32_MAX);
  error.print();
  REQUIRE(error.worst() <= 0.5);
  REQUIRE(length_mm({INT32_MIN, INT32_MIN, INT32_MIN}) == 3719550787u);  // sqrt(3) * 2^31
}

TEST_CASE("normalise is within 1 LSB of the true direction at every scale") {
  RandomInputs in(63);
  WorstError error("normalize (LSB of q30)");
  auto check = [&](int32_t x, int32_t y, int32_t z) {
    const UnitVec3 u = normalize_mm({x, y, z});
    if (x == 0 && y == 0 && z == 0) {
      REQUIRE_FALSE(u.valid);
      REQUIRE((u.v.x == 0 && u.v.y == 0 && u.v.z == 0));
      return;
    }
    REQUIRE(u.valid);
    const UnitVec3 same = normalize_q30({x, y, z});
    REQUIRE((same.v.x == u.v.x && same.v.y == u.v.y && same.v.z == u.v.z));
    const long double lx = x, ly = y, lz = z;
    const long double scale = kQ30One / std::sqrt(lx * lx + ly * ly + lz * lz);
    error.add(static_cast<double>(lx * scale - u.v.x), {x, y, z});
    error.add(static_cast<double>(ly * scale - u.v.y), {x, y, z});
    error.add(static_cast<double>(lz * scale - u.v.z), {x, y, z});
  };
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i)
    check(in.any_int32(), in.any_int32(), in.any_int32());
  // The same direction at all widths: scaling up must not invent precision errors.
  for (int i = 0; i < puppet::test::random_trials(200000); ++i) {
    const int bits = 1 + static_cast<int>(in.bits() % 31);
    check(in.int_of_width(bits), in.int_of_width(bits), in.int_of_width(bits));
  }
  for (int32_t x = -12; x <= 12; ++x) {
    for (int32_t y = -12; y <= 12; ++y) {
      for (int32_t z = -12; z <= 12; ++z) check(x, y, z);
    }
  }
  const int32_t edges[] = {0, 1, -1, INT32_MAX, INT32_MIN, INT32_MIN + 1, 1 << 30};
  for (int32_t x : edges) {
    for (int32_t y : edges) {
      for (int32_t z : edges) check(x, y, z);
    }
  }
  error.print();
  REQUIRE(error.worst() <= 1.0);
  const UnitVec3 axis = normalize_mm({0, -5, 0});
  REQUIRE((axis.v.x == 0 && axis.v.y == -kQ30One && axis.v.z == 0));
}
