// Sine and cosine from + and * alone, for the pose sampler and the placement: libm's sin
// and cos may differ in the last bit between platforms, and a recipe's seed must give the
// same poses everywhere (random_stream.h). Accurate to about 1e-16 for |x| below a few
// hundred radians, which is all the sampler asks (angles within a turn).
#pragma once

namespace puppet::trainer::tracker::synthetic {

struct SinCos {
  double sin = 0, cos = 1;
};

inline SinCos portable_sin_cos(double x) {
  // x = k * pi/2 + r, |r| <= pi/4, with pi/2 in two parts so r keeps its precision.
  constexpr double kHalfPiHigh = 1.5707963267948966, kHalfPiLow = 6.123233995736766e-17;
  const double q = x * (1.0 / kHalfPiHigh);
  const long k = static_cast<long>(q >= 0 ? q + 0.5 : q - 0.5);
  const double r = (x - static_cast<double>(k) * kHalfPiHigh) - static_cast<double>(k) * kHalfPiLow;
  const double r2 = r * r;
  // Taylor series to r^17 and r^16: the first term left out is below 1e-16 for |r| <= pi/4.
  double s = 1.0 / 355687428096000.0;  // 1/17!
  double c = 1.0 / 20922789888000.0;   // 1/16!
  const double sin_terms[] = {
      -1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0, 1.0 / 362880.0,
      -1.0 / 5040.0,          1.0 / 120.0,        -1.0 / 6.0,        1.0};
  const double cos_terms[] = {
      -1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0, 1.0 / 40320.0,
      -1.0 / 720.0,         1.0 / 24.0,        -1.0 / 2.0,       1.0};
  for (double t : sin_terms) s = s * r2 + t;
  for (double t : cos_terms) c = c * r2 + t;
  s *= r;
  switch (((k % 4) + 4) % 4) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace puppet::trainer::tracker::synthetic
