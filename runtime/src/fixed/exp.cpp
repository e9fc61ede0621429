#include "fixed/exp.h"

#include "fixed/wide.h"

namespace puppet::rt {

namespace {

// From gen_constants.py (mpmath, 60 digits).
constexpr uint64_t kInvLn2Q62 = 6653256548922161246u;  // round(2^62 / ln 2)
constexpr uint64_t kLn2Q64 = 12786308645202655660u;    // round(ln 2 * 2^64)
constexpr uint64_t kOneQ62 = uint64_t{1} << 62;
constexpr uint64_t kInverseFactorialQ62[6] = {
    kOneQ62, kOneQ62, kOneQ62 / 2, 768614336404564651u, 192153584101141163u, 38430716820228233u,
};
constexpr int kTableBits = 5;
// round(2^(-j/32) * 2^62).
constexpr uint64_t kExp2NegQ62[1 << kTableBits] = {
    4611686018427387904u, 4512867096753504463u, 4416165660797809419u, 4321536337207803251u,
    4228934724888366668u, 4138317374168289834u, 4049641766413219908u, 3962866294075461077u,
    3877950241171266237u, 3794853764176460055u, 3713537873331429433u, 3633964414346709481u,
    3556096050500581047u, 3479896245120279830u, 3405329244438597040u, 3332360060817827770u,
    3260954456333195553u, 3191078926708050276u, 3122700685593301682u, 3055787649183712190u,
    2990308421163830843u, 2926232277976504838u, 2863529154407056491u, 2802169629476361550u,
    2742124912636209756u, 2683366830260470360u, 2625867812425724110u, 2569600879975159024u,
    2514539631859660218u, 2460658232750154058u, 2407931400915394245u, 2356334396359501942u,
};

uint64_t multiply_q62(uint64_t a, uint64_t b) {
  return shift_right_round_low64(multiply_wide(a, b), 62);
}

}  // namespace

q30_t exp_neg_q16_16(q16_16_t x) {
  if (x <= 0) return kQ30One;
  // x / ln 2 = n + f: exp(-x) = 2^-n * 2^-f. The product is x / ln 2 in Q78 (below 2^94).
  const U128 ratio = multiply_wide(static_cast<uint64_t>(x), kInvLn2Q62);
  const uint64_t n = ratio.hi >> 14;
  // 2^-32 * 2^30 is a quarter LSB: from here on every result rounds to 0.
  if (n >= 32) return 0;
  const uint64_t f = shift_right_low64(ratio, 14);  // the fraction in Q64
  // 2^-f = 2^(-j/32) * exp(-r), r = g * ln 2 < ln 2 / 32 for the remaining bits g.
  const uint64_t j = f >> (64 - kTableBits);
  const uint64_t g = f & ((uint64_t{1} << (64 - kTableBits)) - 1);
  const uint64_t r = shift_right_round_low64(multiply_wide(g, kLn2Q64), 66);  // Q62
  // exp(-r) = 1 - r(1 - r(1/2 - r(1/6 - r(1/24 - r/120)))): every bracket is positive for
  // r < 0.022, and the first omitted term, r^6 / 720, is below 1.5e-13.
  uint64_t p = kInverseFactorialQ62[5];
  for (int k = 4; k >= 0; --k) p = kInverseFactorialQ62[k] - multiply_q62(r, p);
  // 2^(-j/32) * exp(-r) in Q124, scaled by 2^-n to q30 with one rounding.
  const uint64_t result =
      shift_right_round_low64(multiply_wide(kExp2NegQ62[j], p), 94 + static_cast<int>(n));
  return static_cast<q30_t>(result);
}

}  // namespace puppet::rt
