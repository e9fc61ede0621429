#include "fixed/cordic.h"

#include "fixed/bits.h"

namespace puppet::rt {

// round(atan(2^-i) / (2 pi) * 2^64), from gen_constants.py (mpmath, 60 digits); entry 0 is
// exactly an eighth of a turn.
const uint64_t kCordicAtanTurns[] = {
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

namespace {

// One micro-rotation by atan(2^-i), counter-clockwise or clockwise; it also scales the
// vector by sqrt(1 + 2^-2i), the gain the inverse-gain start cancels.
void micro_rotate(int64_t& x, int64_t& y, int i, bool counter_clockwise) {
  const int64_t dx = shift_right_floor(y, i);
  const int64_t dy = shift_right_floor(x, i);
  if (counter_clockwise) {
    x -= dx;
    y += dy;
  } else {
    x += dx;
    y -= dy;
  }
}

}  // namespace

uint64_t cordic_vector_angle(uint64_t x, uint64_t y) {
  // Scale so that the larger input has its top bit at bit 58: the rotations grow the
  // vector by K * sqrt(2) < 2.33, which stays below 2^61, and the shifted-out bits of the
  // smaller steps keep 58 bits of precision.
  const uint64_t larger = x > y ? x : y;
  if (larger == 0) return 0;
  const int shift = clz64(larger) - 5;
  int64_t vx = static_cast<int64_t>(shift >= 0 ? x << shift : x >> -shift);
  int64_t vy = static_cast<int64_t>(shift >= 0 ? y << shift : y >> -shift);
  int64_t angle = 0;
  for (int i = 0; i < kCordicSteps; ++i) {
    // Rotate toward the x axis; x stays positive, y may overshoot below zero.
    const bool counter_clockwise = vy < 0;
    micro_rotate(vx, vy, i, counter_clockwise);
    const int64_t step = static_cast<int64_t>(kCordicAtanTurns[i]);
    angle += counter_clockwise ? -step : step;
  }
  // The residual can carry the sum a hair past the quadrant's ends.
  if (angle < 0) return 0;
  if (angle > (int64_t{1} << 62)) return uint64_t{1} << 62;
  return static_cast<uint64_t>(angle);
}

CosSinQ60 cordic_rotate(int64_t angle) {
  int64_t vx = kCordicInverseGainQ60;
  int64_t vy = 0;
  for (int i = 0; i < kCordicSteps; ++i) {
    // Rotate toward the remaining angle, which goes to 0.
    const bool counter_clockwise = angle >= 0;
    micro_rotate(vx, vy, i, counter_clockwise);
    const int64_t step = static_cast<int64_t>(kCordicAtanTurns[i]);
    angle -= counter_clockwise ? step : -step;
  }
  return {vx, vy};
}

}  // namespace puppet::rt
