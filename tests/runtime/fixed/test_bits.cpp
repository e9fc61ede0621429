// bits.h and wide.h: the defined-behaviour primitives against exact 128-bit references.
#include <catch2/catch.hpp>

#include <random>

#include "exact.h"
#include "fixed/bits.h"
#include "fixed/wide.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

int reference_clz(uint64_t v, int width) {
  int n = 0;
  for (int bit = width - 1; bit >= 0 && ((v >> bit) & 1u) == 0; --bit) ++n;
  return n;
}

// Values that hit every edge: 0, +-1, powers of two and their neighbours, the extremes.
std::vector<int64_t> edge_values64() {
  std::vector<int64_t> v = {0, 1, -1, INT64_MAX, INT64_MIN, INT64_MIN + 1, INT64_MAX - 1};
  for (int b = 0; b < 63; ++b) {
    const int64_t p = int64_t{1} << b;
    for (int64_t x : {p, p - 1, p + 1}) {
      v.push_back(x);
      v.push_back(-x);
    }
  }
  return v;
}

}  // namespace

// The helpers are constexpr: the compiler evaluates them too.
static_assert(clz32(0) == 32 && clz32(1) == 31 && clz32(0x80000000u) == 0);
static_assert(clz32_portable(0) == 32 && clz32_portable(1) == 31);
static_assert(clz64(0) == 64 && clz64(uint64_t{1} << 40) == 23);
static_assert(shift_right_floor(int32_t{-1}, 31) == -1 && shift_right_floor(int32_t{-5}, 1) == -3);
static_assert(shift_right_round(int64_t{-3}, 1) == -1 && shift_right_round(int64_t{3}, 1) == 2);
static_assert(magnitude32(INT32_MIN) == 0x80000000u && negate_saturated(INT32_MIN) == INT32_MAX);
static_assert(as_signed64(~uint64_t{0}) == -1 && as_signed64(uint64_t{1} << 63) == INT64_MIN);

TEST_CASE("clz32 and clz64 count leading zeros of every bit pattern width") {
  std::mt19937_64 rng(1);
  for (int b = 0; b < 64; ++b) {
    const uint64_t p = uint64_t{1} << b;
    for (uint64_t v : {p, p | (p >> 1), p | 1u, (p << 1) - 1}) {
      REQUIRE(clz64(v) == reference_clz(v, 64));
      if (v <= UINT32_MAX) {
        REQUIRE(clz32(static_cast<uint32_t>(v)) == reference_clz(v, 32));
        REQUIRE(clz32_portable(static_cast<uint32_t>(v)) == reference_clz(v, 32));
      }
    }
  }
  for (int i = 0; i < puppet::test::random_trials(200000); ++i) {
    const uint64_t v = rng() >> (rng() % 64);
    REQUIRE(clz64(v) == reference_clz(v, 64));
    REQUIRE(clz32(static_cast<uint32_t>(v)) == reference_clz(static_cast<uint32_t>(v), 32));
    REQUIRE(clz32_portable(static_cast<uint32_t>(v)) ==
            reference_clz(static_cast<uint32_t>(v), 32));
  }
  REQUIRE(clz64(0) == 64);
}

TEST_CASE("shift_right_floor and shift_right_round are the exact floor and rounding") {
  std::mt19937_64 rng(2);
  std::vector<int64_t> values = edge_values64();
  for (int i = 0; i < puppet::test::random_trials(100000); ++i)
    values.push_back(static_cast<int64_t>(rng()) >> (rng() % 63));
  for (int64_t x : values) {
    for (int n = 0; n < 64; ++n) {
      REQUIRE(shift_right_floor(x, n) == floor_shift(x, n));
      if (n >= 1 && n <= 62) REQUIRE(shift_right_round(x, n) == round_shift(x, n));
      if (n < 32 && x >= INT32_MIN && x <= INT32_MAX) {
        const int32_t x32 = static_cast<int32_t>(x);
        REQUIRE(shift_right_floor(x32, n) == floor_shift(x32, n));
      }
    }
  }
}

TEST_CASE("saturation, magnitude and sign helpers") {
  REQUIRE(saturate32(int64_t{INT32_MAX} + 1) == INT32_MAX);
  REQUIRE(saturate32(int64_t{INT32_MIN} - 1) == INT32_MIN);
  REQUIRE(saturate32(INT64_MIN) == INT32_MIN);
  REQUIRE(saturate32(-7) == -7);
  REQUIRE(magnitude32(-7) == 7u);
  REQUIRE(magnitude32(INT32_MAX) == 0x7FFFFFFFu);
  REQUIRE(negate_saturated(5) == -5);
  REQUIRE(signed_saturated(uint64_t{1} << 31, true) == INT32_MIN);
  REQUIRE(signed_saturated((uint64_t{1} << 31) + 1, true) == INT32_MIN);
  REQUIRE(signed_saturated(uint64_t{1} << 31, false) == INT32_MAX);
  REQUIRE(signed_saturated(12, true) == -12);
  REQUIRE(signed_saturated(UINT64_MAX, false) == INT32_MAX);
  for (int64_t x : edge_values64()) REQUIRE(as_signed64(static_cast<uint64_t>(x)) == x);
}

TEST_CASE("WideSum holds sums of four int32 products exactly") {
  std::mt19937_64 rng(3);
  const int32_t edges[] = {0, 1, -1, INT32_MAX, INT32_MIN, INT32_MIN + 1, 1 << 30, -(1 << 30)};
  auto random32 = [&] {
    if (rng() % 4 == 0) return edges[rng() % 8];
    return static_cast<int32_t>(static_cast<int64_t>(rng() >> 32) - (int64_t{1} << 31)) >>
           (rng() % 32);
  };
  for (int i = 0; i < puppet::test::random_trials(300000); ++i) {
    WideSum sum;
    int128 exact = 0;
    const int terms = 1 + static_cast<int>(rng() % 4);
    for (int t = 0; t < terms; ++t) {
      const int32_t a = random32(), b = random32();
      if (rng() % 2) {
        sum.add_product(a, b);
        exact += int128{a} * b;
      } else {
        sum.subtract_product(a, b);
        exact -= int128{a} * b;
      }
    }
    REQUIRE(sum.negative() == (exact < 0));
    const int128 as64 = exact > INT64_MAX ? INT64_MAX : exact < INT64_MIN ? INT64_MIN : exact;
    REQUIRE(sum.saturated64() == as64);
    for (int n : {2, 16, 29, 30, 31, 32}) {
      REQUIRE(sum.round_shift_saturated(n) == puppet::test::clamp_to_int32(round_shift(exact, n)));
    }
  }
  // Four INT32_MIN squares: 2^64, past int64.
  WideSum big;
  for (int t = 0; t < 4; ++t) big.add_product(INT32_MIN, INT32_MIN);
  REQUIRE(big.saturated64() == INT64_MAX);
  REQUIRE(big.round_shift_saturated(30) == INT32_MAX);
}

TEST_CASE("multiply_wide, its 32-bit halves and the 128-bit shifts match unsigned __int128") {
  std::mt19937_64 rng(4);
  const uint64_t edges[] = {
      0, 1, 2, UINT64_MAX, UINT64_MAX - 1, uint64_t{1} << 63, 0xFFFFFFFFu, uint64_t{1} << 32};
  for (int i = 0; i < puppet::test::random_trials(300000); ++i) {
    const uint64_t a = i < 64 ? edges[i % 8] : rng() >> (rng() % 64);
    const uint64_t b = i < 64 ? edges[i / 8] : rng() >> (rng() % 64);
    const U128 p = multiply_wide(a, b);
    const U128 halves = multiply_wide_by_halves(a, b);  // the 32-bit targets' path
    const uint128 exact = uint128{a} * b;
    REQUIRE(p.hi == static_cast<uint64_t>(exact >> 64));
    REQUIRE(p.lo == static_cast<uint64_t>(exact));
    REQUIRE(halves.hi == p.hi);
    REQUIRE(halves.lo == p.lo);
    const int n = static_cast<int>(rng() % 128);
    REQUIRE(shift_right_low64(p, n) == static_cast<uint64_t>(exact >> n));
    if (n >= 1) {
      // Exact rounding of the 128-bit value, taken modulo 2^64 (the sum may pass 2^128).
      const uint128 rounded = (exact >> n) + ((exact >> (n - 1)) & 1u);
      REQUIRE(shift_right_round_low64(p, n) == static_cast<uint64_t>(rounded));
    }
  }
}
