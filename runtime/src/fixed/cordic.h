// CORDIC kernels shared by atan2 and sin/cos: shifts and adds on 64-bit state, angles in
// Q64 turns (a full turn is 2^64, so reducing an angle modulo a turn is free and exact).
// 48 steps leave a residual angle below atan(2^-47) = 2^-47 rad: 2^-17 of a q30 LSB (40
// steps measurably left 0.002 LSB).
#pragma once

#include <stdint.h>

namespace puppet::rt {

constexpr int kCordicSteps = 48;

// round(atan(2^-i) / (2 pi) * 2^64), i = 0 .. kCordicSteps - 1 (cordic.cpp). Defined there,
// not inline here: an inline table is a GNU "unique" symbol, which a static archive's symbol
// check would have to explain.
extern const uint64_t kCordicAtanTurns[kCordicSteps];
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
