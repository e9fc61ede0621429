// The CORDIC kernels and their tables against long double (64-bit mantissa): the tables
// to within the reference's own rounding, the kernels at their internal precision.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "error_stats.h"
#include "fixed/cordic.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

constexpr long double kTurn = 18446744073709551616.0L;  // 2^64
const long double kPi = std::acos(-1.0L);

}  // namespace

TEST_CASE("the CORDIC tables are atan(2^-i) in Q64 turns and the inverse gain") {
  for (int i = 0; i < kCordicSteps; ++i) {
    const long double expected = std::atan(std::ldexp(1.0L, -i)) / (2 * kPi) * kTurn;
    // With a 64-bit long double the entries near 2^61 are checked to a few units.
    REQUIRE(std::fabs(static_cast<long double>(kCordicAtanTurns[i]) - expected) <=
            std::ldexp(expected, -61) + 0.5L + 4 * puppet::test::reference_ulp(expected));
  }
  REQUIRE(kCordicAtanTurns[0] == uint64_t{1} << 61);
  long double gain = 1;
  for (int i = 0; i < kCordicSteps; ++i) gain *= std::sqrt(1 + std::ldexp(1.0L, -2 * i));
  REQUIRE(std::fabs(kCordicInverseGainQ60 - std::ldexp(1.0L, 60) / gain) <=
          64 + 4 * puppet::test::reference_ulp(std::ldexp(1.0L, 60)));
}

TEST_CASE("the CORDIC kernels are accurate far beyond the output formats") {
  std::mt19937_64 rng(111);
  WorstError rotate_error("cordic_rotate (units of 2^-60)");
  WorstError vector_error("cordic_vector_angle (units of 2^-64 turn)");
  for (int i = 0; i < puppet::test::random_trials(200000); ++i) {
    const int64_t angle = static_cast<int64_t>(rng() >> 2) - (int64_t{1} << 61);  // +-1/8 turn
    const CosSinQ60 cs = cordic_rotate(angle);
    const long double radians = angle / kTurn * 2 * kPi;
    rotate_error.add(static_cast<double>(std::cos(radians) * std::ldexp(1.0L, 60) - cs.cos),
                     {angle});
    rotate_error.add(static_cast<double>(std::sin(radians) * std::ldexp(1.0L, 60) - cs.sin),
                     {angle});
    const uint64_t x = rng() >> (rng() % 64), y = rng() >> (rng() % 64);
    if (x == 0 && y == 0) continue;
    const long double expected =
        std::atan2(static_cast<long double>(y), static_cast<long double>(x)) / (2 * kPi) * kTurn;
    vector_error.add(static_cast<double>(expected - cordic_vector_angle(x, y)),
                     {static_cast<long long>(x >> 1), static_cast<long long>(y >> 1)});
  }
  rotate_error.print();
  vector_error.print();
  // Both are the residual of 48 steps, atan(2^-47) = 2^-47 rad (2^13 units of 2^-60,
  // 20861 units of 2^-64 turn), plus a few units of truncation: 2^-17 of a q30 LSB and
  // 2^-19 of a q28 LSB. The references' own rounding at 2^60 and 2^62 adds to that.
  REQUIRE(rotate_error.worst() <= 8192 + 64 + 2 * puppet::test::reference_ulp(0x1p60L));
  REQUIRE(vector_error.worst() <= 20861 + 256 + 2 * puppet::test::reference_ulp(0x1p62L));
}
