// CORDIC kernels shared by atan2 and sin/cos: shifts and adds on 64-bit state, angles in
// Q64 turns (a full turn is 2^64, so reducing an angle modulo a turn is free and exact).
// 48 steps leave a residual angle below atan(2^-47) = 2^-47 rad: 2^-17 of a q30 LSB (40
// steps measurably left 0.002 LSB).
#pragma once

#include <stdint.h>

namespace puppet::rt {

constexpr int kCordicSteps = 48;

// round(atan(2^-i) / (2 pi) * 2^64), from gen_constants.py (mpmath, 60 digits); entry 0 is
// exactly an eighth of a turn.
inline constexpr uint64_t kCordicAtanTurns[] = {
    2305843009213693952u,
    1361218612134873190u,
    719230530580881038u,
    365092647525521947u,
    183254791493294829u,
    91716730292036216u,
    45869556482713130u,
    22936177926750895u,
    11468263948075831u,
    5734153847876408u,
    2867079658191483u,
    1433540170878135u,
    716770128161890u,
    358385069421298u,
    179192535378193u,
    89596267772540u,
    44798133896700u,
    22399066949654u,
    11199533474990u,
    5599766737515u,
    2799883368760u,
    1399941684380u,
    699970842190u,
    349985421095u,
    174992710548u,
    87496355274u,
    43748177637u,
    21874088818u,
    10937044409u,
    5468522205u,
    2734261102u,
    1367130551u,
    683565276u,
    341782638u,
    170891319u,
    85445659u,
    42722830u,
    21361415u,
    10680707u,
    5340354u,
    2670177u,
    1335088u,
    667544u,
    333772u,
    166886u,
    83443u,
    41722u,
    20861u,
};
static_assert(sizeof(kCordicAtanTurns) / sizeof(kCordicAtanTurns[0]) == kCordicSteps,
              "one angle per step");
// round(2^60 / K), K = prod over the steps of sqrt(1 + 2^-2i) (the CORDIC gain).
constexpr int64_t kCordicInverseGainQ60 = 700114967507363238;

// The angle of (x, y) for x, y >= 0, not both 0, in Q64 turns within [0, 2^62]
// (vectoring mode). Any magnitudes: the pair is scaled to a 59-bit maximum first.
uint64_t cordic_vector_angle(uint64_t x, uint64_t y);

struct CosSinQ60 {
  int64_t cos;
  int64_t sin;
};

// cos and sin of `angle` (Q64 turns, |angle| <= 2^61, an eighth of a turn) at scale 2^60
// (rotation mode, started at 1/K so that the gain cancels).
CosSinQ60 cordic_rotate(int64_t angle);

}  // namespace puppet::rt
