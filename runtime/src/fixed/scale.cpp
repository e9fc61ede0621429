#include "fixed/scale.h"

namespace puppet::rt {

void scale_components(const int64_t* in, int n, int shift, int32_t* out) {
  for (int i = 0; i < n; ++i) {
    const uint64_t u = static_cast<uint64_t>(in[i]);
    const uint64_t magnitude = in[i] < 0 ? 0u - u : u;  // INT64_MIN gives 2^63
    // Rounded, halves up: below 2^(31 + shift) the result is at most 2^31, which only the
    // negative side can hold; the positive side stops one short.
    const uint64_t m =
        shift > 0 ? (magnitude >> shift) + ((magnitude >> (shift - 1)) & 1u) : magnitude << -shift;
    out[i] = in[i] < 0 ? (m >= (uint64_t{1} << 31) ? INT32_MIN : -static_cast<int32_t>(m))
                       : (m >= (uint64_t{1} << 31) ? INT32_MAX : static_cast<int32_t>(m));
  }
}

bool scale_up_to_full_range(const int32_t* in, int n, int32_t* out) {
  uint32_t largest = 0;
  for (int i = 0; i < n; ++i) {
    if (magnitude32(in[i]) > largest) largest = magnitude32(in[i]);
  }
  const int shift = largest == 0 ? 0 : clz32(largest) - 1;  // top bit to bit 30
  for (int i = 0; i < n; ++i) {
    // Multiplying rather than shifting keeps negative values defined; |result| < 2^31.
    out[i] = shift > 0 ? in[i] * (int32_t{1} << shift) : in[i];
  }
  return largest != 0;
}

}  // namespace puppet::rt
