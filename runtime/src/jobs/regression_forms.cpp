// The forms of RegressionChannelRecord in fixed point (jobs/regression_job.h).
#include "fixed/bits.h"
#include "fixed/reciprocal.h"
#include "fixed/wide.h"
#include "jobs/regression_job.h"

namespace puppet::rt {

namespace {

// Q24 parameters against Q28 angles.
constexpr int kToAngle = 28 - kRegressionParamFracBits;

int64_t param_as_angle(int32_t p) {
  return int64_t{p} * (int64_t{1} << kToAngle);
}

uint64_t magnitude64(int64_t v) {
  const uint64_t u = static_cast<uint64_t>(v);
  return v < 0 ? 0u - u : u;
}

U128 add(U128 a, U128 b) {
  const uint64_t lo = a.lo + b.lo;
  return {a.hi + b.hi + (lo < a.lo ? 1u : 0u), lo};
}

int clz128(U128 v) {
  return v.hi != 0 ? clz64(v.hi) : 64 + clz64(v.lo);
}

// 1 / (1 + (x / B)^2) = B^2 / (B^2 + x^2) in q30, for x and B > 0 at one scale (Q28). Both
// squares are exact in 128 bits (|x|, B < 2^36); the sum is cut to its top 32 bits
// (relative error below 2^-31) and the quotient rounded once.
uint32_t bell_ratio_q30(int64_t x, int64_t width) {
  const uint64_t b = magnitude64(width), m = magnitude64(x);
  const U128 b2 = multiply_wide(b, b);
  const U128 den = add(b2, multiply_wide(m, m));
  const int bits = 128 - clz128(den);
  const int cut = bits > 32 ? bits - 32 : 0;
  const uint64_t den32 = shift_right_low64(den, cut);
  const uint64_t num32 = shift_right_low64(b2, cut);  // <= den32 < 2^32
  return divide_rounded(num32 << 30, static_cast<uint32_t>(den32));
}

// (A - C) r + C in angle_q28_t, for r in q30 within [0, 1].
angle_q28_t bell_value(int32_t level, int32_t asymptote, uint32_t ratio) {
  const int64_t rise = int64_t{level} - asymptote;  // Q24, within 2^32
  const int64_t scaled = shift_right_round(rise * int64_t{ratio}, 30 - kToAngle);
  return saturate32(scaled + param_as_angle(asymptote));
}

}  // namespace

bool regression_record_valid(const RegressionChannelRecord& r) {
  if (r.reserved != 0 || r.form > static_cast<uint8_t>(RegressionForm::Centred)) return false;
  const RegressionForm form = static_cast<RegressionForm>(r.form);
  const int used = form == RegressionForm::None       ? 0
                   : form == RegressionForm::Constant ? 1
                   : form == RegressionForm::Affine   ? 2
                   : form == RegressionForm::Paper    ? 3
                                                      : 4;
  for (int i = used; i < 4; ++i) {
    if (r.params[i] != 0) return false;
  }
  // B > 0: a bell of width 0 divides 0 by 0 at its centre.
  return used < 3 || r.params[1] > 0;
}

angle_q28_t evaluate_regression(const RegressionChannelRecord& r, angle_q28_t p_u) {
  const int32_t* p = r.params;
  switch (static_cast<RegressionForm>(r.form)) {
    case RegressionForm::Constant:
      return saturate32(param_as_angle(p[0]));
    case RegressionForm::Affine: {
      // a p_u in Q52 (|a p_u| <= 2^62) plus b in Q52 (within 2^59): no overflow.
      const int64_t sum = int64_t{p[0]} * p_u + int64_t{p[1]} * (int64_t{1} << 28);
      return saturate32(shift_right_round(sum, kRegressionParamFracBits));
    }
    case RegressionForm::Paper:
      return bell_value(p[0], p[2], bell_ratio_q30(p_u, param_as_angle(p[1])));
    case RegressionForm::Centred:
      return bell_value(p[0], p[2],
                        bell_ratio_q30(int64_t{p_u} - param_as_angle(p[3]), param_as_angle(p[1])));
    case RegressionForm::None:
      break;
  }
  return 0;
}

}  // namespace puppet::rt
