// exp_neg_q16_16 against double exp: every Q16.16 input from 0 to past the point where the
// result reaches 0 (exhaustive), a sweep of the rest of the int32 range (which must give
// exactly 0), and negative inputs (exactly 1.0).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "error_stats.h"
#include "fixed/exp.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

TEST_CASE("exp_neg_q16_16 is within its bound for every input that gives a nonzero result") {
  WorstError error("exp_neg_q16_16 (LSB of q30)");
  // exp(-x) * 2^30 < 1/2 from x = 31 ln 2 on; 1.5M covers it with room.
  const int32_t last = 1500000;
  q30_t previous = kQ30One;
  int32_t first_zero = -1;
  for (int32_t x = 0; x <= last; ++x) {
    const q30_t got = exp_neg_q16_16(x);
    error.add(std::exp(-std::ldexp(static_cast<double>(x), -16)) * kQ30One - got, {x});
    REQUIRE(got <= previous);  // non-increasing, like exp(-x)
    previous = got;
    if (got == 0 && first_zero < 0) first_zero = x;
  }
  error.print();
  std::printf("[measured] exp_neg_q16_16: first input giving 0 is %d (%.6f)\n", first_zero,
              first_zero / 65536.0);
  REQUIRE(error.worst() <= 0.5005);
  // The first zero is where exp(-x) * 2^30 falls to 1/2: x = 31 ln 2.
  REQUIRE(first_zero == static_cast<int32_t>(std::ceil(31 * std::log(2.0) * 65536)));
}

TEST_CASE("exp_neg_q16_16 is exactly 0 for large x and exactly 1 for x <= 0") {
  for (int64_t x = 1500000; x <= INT32_MAX; x += 997)
    REQUIRE(exp_neg_q16_16(static_cast<int32_t>(x)) == 0);
  REQUIRE(exp_neg_q16_16(INT32_MAX) == 0);
  std::mt19937 rng(51);
  for (int i = 0; i < puppet::test::random_trials(100000); ++i) {
    REQUIRE(exp_neg_q16_16(-static_cast<int32_t>(rng() >> 1)) == kQ30One);
  }
  REQUIRE(exp_neg_q16_16(0) == kQ30One);
  REQUIRE(exp_neg_q16_16(INT32_MIN) == kQ30One);
  REQUIRE(exp_neg_q16_16(1) == kQ30One - (1 << 14));  // exp(-2^-16) * 2^30 = 2^30 - 2^14 + 0.125
  REQUIRE(exp_neg_q16_16(kQ16One) == 395007542);      // exp(-1) * 2^30 = 395007542.18
}
