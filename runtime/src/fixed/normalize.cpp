#include "fixed/normalize.h"

#include "fixed/bits.h"
#include "fixed/isqrt.h"
#include "fixed/reciprocal.h"
#include "fixed/scale.h"

namespace puppet::rt {

bool normalize_components(const int32_t* in, int n, q30_t* out) {
  int32_t scaled[4];
  if (!scale_up_to_full_range(in, n, scaled)) return false;
  // With the largest magnitude in [2^30, 2^31] the rounded length, in [2^30, 2^32), is
  // within 2^-31 of the true one, relative. The squares fit 64 bits unless all four
  // components are INT32_MIN (a sum of 2^64); halving those is exact.
  uint64_t magnitude[4] = {0, 0, 0, 0};
  uint64_t sum_of_squares = 0;
  bool overflow = false;
  for (int i = 0; i < n; ++i) {
    magnitude[i] = magnitude32(scaled[i]);
    const uint64_t square = magnitude[i] * magnitude[i];
    overflow = overflow || square > UINT64_MAX - sum_of_squares;
    sum_of_squares += square;  // wraps only when overflow is set
  }
  if (overflow) {
    sum_of_squares = 0;
    for (int i = 0; i < n; ++i) {
      magnitude[i] /= 2;
      sum_of_squares += magnitude[i] * magnitude[i];
    }
  }
  const uint32_t length = isqrt64_rounded(sum_of_squares);
  for (int i = 0; i < n; ++i) {
    // magnitude <= length, so the quotient is at most 2^30.
    const uint32_t unit = divide_rounded(magnitude[i] << 30, length);
    out[i] = signed_saturated(unit, scaled[i] < 0);
  }
  return true;
}

}  // namespace puppet::rt
