// reciprocal_normalized, divide_floor, divide_rounded, divide_q16_16 against exact integer
// division (the test may divide; the runtime does not).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "error_stats.h"
#include "exact.h"
#include "fixed/reciprocal.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

TEST_CASE("reciprocal_normalized is floor((2^63 - 1) / m) over the whole mantissa range") {
  constexpr uint64_t kNumerator = (uint64_t{1} << 63) - 1;
  WorstError error("reciprocal_normalized vs 2^63/m (LSB)");
  auto check = [&](uint32_t m) {
    const uint32_t r = reciprocal_normalized(m);
    REQUIRE(r == kNumerator / m);
    error.add(std::ldexp(1.0L, 63) / m - r, {m});
  };
  for (uint64_t m = uint64_t{1} << 31; m <= UINT32_MAX; m += 251) check(static_cast<uint32_t>(m));
  std::mt19937 rng(21);
  for (int i = 0; i < puppet::test::random_trials(2000000); ++i) check(rng() | 0x80000000u);
  for (uint32_t m : {0x80000000u, 0x80000001u, 0x80000002u, 0xAAAAAAAAu, 0xC0000000u, 0xFFFFFFFEu,
                     0xFFFFFFFFu}) {
    check(m);
  }
  REQUIRE(reciprocal_normalized(0x80000000u) == 0xFFFFFFFFu);  // 2^32 - 1, the one inexact floor
  error.print();
  REQUIRE(error.worst() <= 1.0);
}

TEST_CASE("divide_floor and divide_rounded equal exact division wherever the quotient fits") {
  std::mt19937_64 rng(22);
  long long cases = 0;
  auto check = [&](uint64_t num, uint32_t den) {
    ++cases;
    if (den == 0 || num / den > UINT32_MAX) {
      REQUIRE(divide_floor(num, den) == UINT32_MAX);
      REQUIRE(divide_floor_by_multiplies(num, den) == UINT32_MAX);
      REQUIRE(divide_rounded(num, den) == UINT32_MAX);
      return;
    }
    const uint64_t q = num / den, rem = num % den;
    REQUIRE(divide_floor(num, den) == q);
    REQUIRE(divide_floor_by_multiplies(num, den) == q);  // the path of targets without div
    const uint64_t rounded = q + (2 * rem >= den ? 1 : 0);
    REQUIRE(divide_rounded(num, den) == (rounded > UINT32_MAX ? UINT32_MAX : rounded));
  };
  for (int i = 0; i < puppet::test::random_trials(3000000); ++i) {
    const uint32_t den = static_cast<uint32_t>(rng() >> 32) >> (rng() % 32);
    // A quotient of any width up to 32 bits (and some past it), with any remainder.
    const uint64_t q = (rng() >> 31) >> (rng() % 34);
    const uint64_t rem = den == 0 ? 0 : rng() % den;
    const puppet::test::uint128 num = puppet::test::uint128{q} * den + rem;
    check(num > UINT64_MAX ? UINT64_MAX : static_cast<uint64_t>(num), den);
  }
  for (uint64_t num : {uint64_t{0}, uint64_t{1}, UINT64_MAX, uint64_t{0xFFFFFFFFu},
                       uint64_t{0xFFFFFFFF00000000u}, uint64_t{0xFFFFFFFEFFFFFFFFu}}) {
    for (uint32_t den : {0u, 1u, 2u, 3u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu}) check(num, den);
  }
  std::printf("[measured] divide_floor / divide_rounded: exact in %lld cases\n", cases);
}

TEST_CASE("divide_q16_16 is the correctly rounded, saturated quotient") {
  WorstError error("divide_q16_16 vs num/den (LSB of Q16.16, unsaturated cases)");
  std::mt19937_64 rng(23);
  auto check = [&](int32_t num, int32_t den) {
    const q16_16_t got = divide_q16_16(num, den);
    if (den == 0) {
      REQUIRE(got == (num == 0 ? 0 : num > 0 ? INT32_MAX : INT32_MIN));
      return;
    }
    // Exact reference: |num| * 2^17 + |den| over 2 |den| rounds halves away from zero.
    const uint64_t an = static_cast<uint64_t>(std::llabs(num)),
                   ad = static_cast<uint64_t>(std::llabs(den));
    const uint64_t magnitude = ((an << 17) + ad) / (2 * ad);
    const bool negative = (num < 0) != (den < 0);
    const long long expected =
        negative ? std::max(-static_cast<long long>(magnitude), static_cast<long long>(INT32_MIN))
                 : std::min(static_cast<long long>(magnitude), static_cast<long long>(INT32_MAX));
    REQUIRE(got == expected);
    const double real = static_cast<double>(num) / den * 65536.0;
    if (std::fabs(real) < 2147483647.0) error.add(real - got, {num, den});
  };
  auto random32 = [&] {
    return static_cast<int32_t>(static_cast<int64_t>(rng() >> 32) - (int64_t{1} << 31)) >>
           (rng() % 32);
  };
  for (int i = 0; i < puppet::test::random_trials(3000000); ++i) check(random32(), random32());
  for (int32_t a = -300; a <= 300; ++a) {
    for (int32_t b = -300; b <= 300; ++b) check(a, b);
  }
  const int32_t edges[] = {0, 1, -1, 2, -2, INT32_MAX, INT32_MIN, INT32_MIN + 1, 65536, -65536};
  for (int32_t a : edges) {
    for (int32_t b : edges) check(a, b);
  }
  error.print();
  REQUIRE(error.worst() <= 0.5);
}
