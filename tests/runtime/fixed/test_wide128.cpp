// Wide128, the exact references' 128-bit integer on 32-bit targets: against __int128 on
// every operation where the compiler has one, and against values worked out by hand on
// every target.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "trials.h"
#include "wide128.h"

using puppet::test::Wide128;
using S = Wide128<true>;
using U = Wide128<false>;

TEST_CASE("Wide128: products, sums and shifts of known values") {
  const U max64 = UINT64_MAX;
  const U square = max64 * max64;  // (2^64 - 1)^2 = 2^128 - 2^65 + 1
  REQUIRE(square.hi() == UINT64_MAX - 1);
  REQUIRE(square.lo() == 1);
  REQUIRE((U{1} << 127).hi() == uint64_t{1} << 63);
  REQUIRE(((U{1} << 127) >> 127) == U{1});
  REQUIRE(((S{1} << 127) >> 127) == S{-1});  // arithmetic: the sign bit fills
  REQUIRE((S{-1} >> 100) == S{-1});
  REQUIRE((S{-8} >> 1) == S{-4});
  REQUIRE((S{-7} >> 1) == S{-4});  // floor
  REQUIRE(S{-1} < S{0});
  REQUIRE(U{0} < U{UINT64_MAX} * U{2});
  REQUIRE(S{INT64_MIN} * S{INT64_MIN} == S{1} << 126);
  REQUIRE(static_cast<int64_t>(S{INT64_MIN} + S{-1}) == INT64_MAX);  // the low 64 bits wrap
  REQUIRE((S{INT64_MIN} + S{-1}).hi() == UINT64_MAX);
  REQUIRE(static_cast<double>(S{-3} << 70) == -3.0 * 1180591620717411303424.0);
  REQUIRE(static_cast<long double>(U{5} << 64) == 5.0L * 18446744073709551616.0L);
  S acc = 0;
  acc += S{INT32_MIN} * INT32_MIN;
  acc -= S{3} * -4;
  REQUIRE(acc == S{uint64_t{1} << 62} + 12);
  REQUIRE(((U{UINT64_MAX} * 3) & U{0xFF}) == U{0xFD});
}

#if defined(__SIZEOF_INT128__)
__extension__ typedef __int128 native_s;
__extension__ typedef unsigned __int128 native_u;

namespace {

template <typename W, typename N>
bool same(W w, N n) {
  return w.lo() == static_cast<uint64_t>(n) && w.hi() == static_cast<uint64_t>(n >> 64);
}

// A random 128-bit value of random width, either sign.
native_u random_value(std::mt19937_64& rng) {
  const native_u v = (native_u{rng()} << 64) | rng();
  return v >> (rng() % 128);
}

}  // namespace

TEST_CASE("Wide128 equals __int128 on every operation") {
  std::mt19937_64 rng(128);
  for (int i = 0; i < puppet::test::random_trials(200000); ++i) {
    native_u nau = random_value(rng), nbu = random_value(rng);
    if (rng() % 2) nau = -nau;
    if (rng() % 2) nbu = -nbu;
    const native_s na = static_cast<native_s>(nau), nb = static_cast<native_s>(nbu);
    const S a = S::from_halves(static_cast<uint64_t>(nau >> 64), static_cast<uint64_t>(nau));
    const S b = S::from_halves(static_cast<uint64_t>(nbu >> 64), static_cast<uint64_t>(nbu));
    const U au = U::from_halves(a.hi(), a.lo()), bu = U::from_halves(b.hi(), b.lo());
    const int n = static_cast<int>(rng() % 128);
    REQUIRE(same(a + b, nau + nbu));
    REQUIRE(same(a - b, nau - nbu));
    REQUIRE(same(a * b, nau * nbu));  // modulo 2^128, signed and unsigned alike
    REQUIRE(same(au * bu, nau * nbu));
    REQUIRE(same(a & b, nau & nbu));
    REQUIRE(same(a << n, nau << n));
    REQUIRE(same(a >> n, static_cast<native_u>(na >> n)));
    REQUIRE(same(au >> n, nau >> n));
    REQUIRE((a < b) == (na < nb));
    REQUIRE((au < bu) == (nau < nbu));
    REQUIRE((a <= b) == (na <= nb));
    REQUIRE((a == b) == (na == nb));
    REQUIRE(static_cast<double>(a) == static_cast<double>(na));
    REQUIRE(static_cast<double>(au) == static_cast<double>(nau));
    const int64_t small = static_cast<int64_t>(rng()) >> (rng() % 64);
    REQUIRE(same(S{small}, static_cast<native_s>(small)));
    REQUIRE(
        same(S{static_cast<int32_t>(small)}, static_cast<native_s>(static_cast<int32_t>(small))));
  }
}
#endif
