// atan2_q28 against double atan2 over the whole int32 x int32 plane: circles at every
// radius from 1 to 2^31, a dense grid of small integers (the ratios with the fewest bits),
// random pairs of every magnitude, and all pairs of edge values.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "error_stats.h"
#include "fixed/atan2.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

constexpr double kLsb = 268435456.0;  // 2^28

struct Atan2Check {
  WorstError general{"atan2_q28 (LSB of q28)"};
  WorstError below_negative_x{"atan2_q28 at -kPiQ28 + 1 (LSB of q28)"};

  void operator()(int32_t y, int32_t x) {
    const angle_q28_t got = atan2_q28(y, x);
    REQUIRE(got >= -kPiQ28 + 1);
    REQUIRE(got <= kPiQ28);
    const double error = std::atan2(static_cast<double>(y), static_cast<double>(x)) * kLsb - got;
    // The one place the nearest value is not returned: -kPiQ28 is renamed -kPiQ28 + 1.
    (got == -kPiQ28 + 1 ? below_negative_x : general).add(error, {y, x});
  }
};

int32_t clamp32(double v) {
  return v >= 2147483647.0    ? INT32_MAX
         : v <= -2147483648.0 ? INT32_MIN
                              : static_cast<int32_t>(std::lround(v));
}

}  // namespace

TEST_CASE("atan2_q28 is within its bound over the whole input range") {
  Atan2Check check;
  // Circles: every power of two and three points between, 4096 directions each.
  for (int e = 0; e <= 31; ++e) {
    for (double f : {1.0, 1.25, 1.5, 1.75}) {
      const double radius = std::ldexp(f, e);
      for (int k = 0; k < 4096; ++k) {
        const double a = (k + 0.37) * (2 * M_PI / 4096);
        check(clamp32(radius * std::sin(a)), clamp32(radius * std::cos(a)));
      }
    }
  }
  for (int32_t y = -400; y <= 400; ++y) {
    for (int32_t x = -400; x <= 400; ++x) check(y, x);
  }
  std::mt19937_64 rng(31);
  auto random32 = [&] {
    return static_cast<int32_t>(static_cast<int64_t>(rng() >> 32) - (int64_t{1} << 31)) >>
           (rng() % 32);
  };
  for (int i = 0; i < puppet::test::random_trials(3000000); ++i) check(random32(), random32());
  // Just off the axes and diagonals, where the quadrant logic and the CORDIC's first
  // steps decide.
  for (int i = 0; i < puppet::test::random_trials(200000); ++i) {
    const int32_t big = static_cast<int32_t>(rng() >> 33) | (1 << 30);
    const int32_t small = static_cast<int32_t>(rng() % 5) - 2;
    const int32_t sign = (rng() & 1) ? 1 : -1;
    check(small, sign * big);
    check(sign * big, small);
    check(sign * big, big + small);
  }
  const int32_t edges[] = {
      0, 1, -1, 2, -2, INT32_MAX, INT32_MIN, INT32_MIN + 1, INT32_MAX - 1, 1 << 30, -(1 << 30)};
  for (int32_t y : edges) {
    for (int32_t x : edges) check(y, x);
  }
  check.general.print();
  check.below_negative_x.print();
  REQUIRE(check.general.worst() <= 0.5005);
  REQUIRE(check.below_negative_x.worst() <= 0.5310);
}

TEST_CASE("atan2_q28 names the axes and the half turn exactly") {
  REQUIRE(atan2_q28(0, 0) == 0);
  REQUIRE(atan2_q28(0, 5) == 0);
  REQUIRE(atan2_q28(0, INT32_MIN) == kPiQ28);
  REQUIRE(atan2_q28(0, -1) == kPiQ28);
  REQUIRE(atan2_q28(7, 0) == 421657428);  // round(pi/2 * 2^28)
  REQUIRE(atan2_q28(INT32_MIN, 0) == -421657428);
  REQUIRE(atan2_q28(-1, INT32_MIN) == -kPiQ28 + 1);
  REQUIRE(atan2_q28(5, 5) == 210828714);  // round(pi/4 * 2^28)
  REQUIRE(kPiQ28 == std::lround(M_PI * kLsb));
}
