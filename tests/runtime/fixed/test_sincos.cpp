// sincos_q28 against double sin/cos over the whole int32 angle range (+-8 rad): a dense
// strided sweep, random angles, and the neighbourhoods of every multiple of pi/4.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "error_stats.h"
#include "fixed/sincos.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

TEST_CASE("sincos_q28 is within its bound over the whole angle range") {
  WorstError sin_error("sin_q28 (LSB of q30)");
  WorstError cos_error("cos_q28 (LSB of q30)");
  auto check = [&](int32_t angle) {
    const SinCosQ30 sc = sincos_q28(angle);
    REQUIRE(std::abs(sc.sin) <= kQ30One);
    REQUIRE(std::abs(sc.cos) <= kQ30One);
    const double radians = std::ldexp(static_cast<double>(angle), -28);
    sin_error.add(std::sin(radians) * kQ30One - sc.sin, {angle});
    cos_error.add(std::cos(radians) * kQ30One - sc.cos, {angle});
  };
  for (int64_t a = INT32_MIN; a <= INT32_MAX; a += 1021) check(static_cast<int32_t>(a));
  std::mt19937 rng(41);
  for (int i = 0; i < puppet::test::random_trials(2000000); ++i) check(static_cast<int32_t>(rng()));
  for (int k = -10; k <= 10; ++k) {
    const double centre = k * M_PI / 4 * 268435456.0;
    for (int d = -300; d <= 300; ++d) {
      const double a = std::round(centre) + d;
      if (a >= INT32_MIN && a <= INT32_MAX) check(static_cast<int32_t>(a));
    }
  }
  for (int32_t a : {0, 1, -1, 2, -2, INT32_MAX, INT32_MIN, INT32_MIN + 1, kPiQ28, -kPiQ28})
    check(a);
  sin_error.print();
  cos_error.print();
  REQUIRE(sin_error.worst() <= 0.5005);
  REQUIRE(cos_error.worst() <= 0.5005);
}

TEST_CASE("sincos_q28 is exact at zero and at the axes") {
  REQUIRE(sincos_q28(0).sin == 0);
  REQUIRE(sincos_q28(0).cos == kQ30One);
  REQUIRE(sin_q28(1) == 4);  // sin(2^-28) * 2^30 = 4 - 2^-55
  REQUIRE(cos_q28(1) == kQ30One);
  REQUIRE(sincos_turns(uint64_t{1} << 62).sin == kQ30One);  // a quarter turn
  REQUIRE(sincos_turns(uint64_t{1} << 62).cos == 0);
  REQUIRE(sincos_turns(uint64_t{1} << 63).cos == -kQ30One);  // a half turn
  REQUIRE(sincos_turns(uint64_t{3} << 62).sin == -kQ30One);
}
