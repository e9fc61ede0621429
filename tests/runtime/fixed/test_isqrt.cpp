// isqrt32, isqrt64, isqrt64_rounded: exactness checked by integer arithmetic (the
// reference is the definition r^2 <= x < (r + 1)^2), at every square boundary of the
// 32-bit range, a dense sweep, random values of every magnitude, and the extremes.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "error_stats.h"
#include "exact.h"
#include "fixed/isqrt.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

bool is_floor_root(uint64_t x, uint64_t r) {
  return uint128{r} * r <= x && uint128{r + 1} * (r + 1) > x;
}

// round(sqrt(x)) = r  <=>  (2r - 1)^2 <= 4x < (2r + 1)^2 (no ties for integer x).
bool is_rounded_root(uint64_t x, uint64_t r) {
  const uint128 four_x = uint128{x} * 4;
  const uint128 below = r == 0 ? 0 : uint128{2 * r - 1} * (2 * r - 1);
  return below <= four_x && uint128{2 * r + 1} * (2 * r + 1) > four_x;
}

}  // namespace

TEST_CASE("isqrt32 is the exact floor over the whole uint32 range") {
  WorstError error("isqrt32 vs sqrt (real-valued, units)");
  auto check = [&](uint32_t x) {
    const uint16_t r = isqrt32(x);
    REQUIRE(is_floor_root(x, r));
    error.add(std::sqrt(static_cast<double>(x)) - r, {x});
  };
  // Both sides of every square boundary: r^2 - 1, r^2, and (r + 1)^2 - 1.
  for (uint32_t r = 0; r <= 0xFFFFu; ++r) {
    const uint32_t square = r * r;
    check(square);
    if (r > 0) check(square - 1);
    check(square + 2 * r);
  }
  for (uint64_t x = 0; x <= UINT32_MAX; x += 4093) check(static_cast<uint32_t>(x));
  std::mt19937 rng(11);
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) check(rng() >> (rng() % 32));
  check(UINT32_MAX);
  error.print();
  REQUIRE(error.worst() < 1.0);
}

TEST_CASE("isqrt64 is the exact floor over the whole uint64 range") {
  WorstError error("isqrt64 vs sqrt (real-valued, units)");
  auto check = [&](uint64_t x) {
    const uint32_t r = isqrt64(x);
    REQUIRE(is_floor_root(x, r));
    error.add(std::sqrt(static_cast<long double>(x)) - r, {static_cast<long long>(x >> 1)});
  };
  std::mt19937_64 rng(12);
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    // A random root of any width and the values around its square.
    const uint64_t r = (rng() >> 32) >> (rng() % 32);
    const uint64_t square = r * r;
    check(square);
    if (r > 0) check(square - 1);
    check(square + 2 * r);
    check(rng() >> (rng() % 64));
  }
  for (uint64_t x :
       {uint64_t{0}, uint64_t{1}, uint64_t{2}, uint64_t{3}, uint64_t{4}, UINT64_MAX, UINT64_MAX - 1,
        uint64_t{0xFFFFFFFE00000001u}, uint64_t{0xFFFFFFFE00000000u}}) {
    check(x);
  }
  REQUIRE(isqrt64(UINT64_MAX) == UINT32_MAX);
  error.print();
  // is_floor_root is the exact proof; this is the double-valued view of it. Rounding x to a
  // long double moves sqrt(x) by up to ulp(x) / (4 sqrt(x)), at most ulp(2^64) / 2^33.
  REQUIRE(error.worst() < 1.0 + puppet::test::reference_ulp(0x1p64L) / 0x1p33L);
}

TEST_CASE("isqrt64_rounded rounds to nearest up to (2^32 - 1/2)^2, then saturates") {
  WorstError error("isqrt64_rounded vs sqrt, up to (2^32 - 1/2)^2 (units)");
  WorstError saturated("isqrt64_rounded vs sqrt, above (2^32 - 1/2)^2 (units)");
  // (2^32 - 1/2)^2 = 2^64 - 2^32 + 1/4: from 2^64 - 2^32 + 1 on, the root rounds to 2^32.
  constexpr uint64_t kLastExact = UINT64_MAX - 0xFFFFFFFFu;
  auto check = [&](uint64_t x) {
    const uint32_t r = isqrt64_rounded(x);
    const double e = static_cast<double>(std::sqrt(static_cast<long double>(x)) - r);
    if (x <= kLastExact) {
      REQUIRE(is_rounded_root(x, r));
      error.add(e, {static_cast<long long>(x >> 1)});
    } else {
      REQUIRE(r == UINT32_MAX);
      saturated.add(e, {static_cast<long long>(x >> 1)});
    }
  };
  std::mt19937_64 rng(13);
  for (int i = 0; i < puppet::test::random_trials(1000000); ++i) {
    // Around r^2 + r, where the rounding turns.
    const uint64_t r = (rng() >> 32) >> (rng() % 32);
    const uint64_t turn = r * r + r;
    check(turn);
    check(turn + 1);
    check(r * r);
    check(rng() >> (rng() % 64));
  }
  for (uint64_t x : {uint64_t{0}, uint64_t{1}, uint64_t{2}, uint64_t{3}, kLastExact, kLastExact + 1,
                     UINT64_MAX}) {
    check(x);
  }
  for (uint64_t k = 0; k < 1000; ++k) check(kLastExact + 1 + k * 4294967);
  error.print();
  saturated.print();
  REQUIRE(error.worst() <= 0.5);
  REQUIRE(saturated.worst() <= 1.0);
}
