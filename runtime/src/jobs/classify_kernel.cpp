#include "fixed/bits.h"
#include "fixed/exp.h"
#include "fixed/wide.h"
#include "jobs/classify_stages.h"

namespace puppet::rt {

namespace {

constexpr int64_t kMaxDifference = INT32_MAX;  // |d| clamped here keeps d^2 below 2^62
constexpr int kExpArgumentFracBits = 16;       // exp_neg_q16_16 takes Q16.16

// round(v / 2^n) for n in [1, 127], saturated to INT32_MAX.
int32_t shift_right_round_saturated(U128 v, int n) {
  // The quotient needs more than 64 bits exactly when the high word's bits above n do.
  if (n < 64 && (v.hi >> n) != 0) return INT32_MAX;
  const uint64_t floor_part = shift_right_low64(v, n);
  if (floor_part >= INT32_MAX) return INT32_MAX;
  return static_cast<int32_t>(shift_right_round_low64(v, n));
}

// |y - sv|^2 in Q48 (both in Q24), saturated at UINT64_MAX.
uint64_t squared_distance(const int32_t* y, const int16_t* sv, size_t dims, int sv_to_input) {
  uint64_t sum = 0;
  for (size_t d = 0; d < dims; ++d) {
    int64_t diff = int64_t{y[d]} - int64_t{sv[d]} * sv_to_input;
    if (diff > kMaxDifference) diff = kMaxDifference;
    if (diff < -kMaxDifference) diff = -kMaxDifference;
    const uint64_t square = static_cast<uint64_t>(diff * diff);
    sum = square > UINT64_MAX - sum ? UINT64_MAX : sum + square;
  }
  return sum;
}

}  // namespace

void kernel_values(const ClassifierModel& model, const int32_t* input, int32_t* kernel) {
  const ClassifierHeader& h = *model.header;
  const int16_t* sv = model.support_vectors.data;
  if (h.kernel == static_cast<uint8_t>(KernelKind::Linear)) {
    // y . sv: Q24 * raw / 2^sv_shift, products below 2^46.
    for (size_t v = 0; v < h.support_vectors; ++v, sv += h.dims) {
      int64_t sum = 0;
      for (size_t d = 0; d < h.dims; ++d) sum += int64_t{input[d]} * sv[d];
      kernel[v] = saturate32(h.sv_shift == 0 ? sum : shift_right_round(sum, h.sv_shift));
    }
    return;
  }
  // exp(-gamma d^2): d^2 in Q48 times gamma = mantissa / 2^gamma_shift, to Q16.16, rounded
  // once; an argument past the int32 range is far past where exp reaches 0.
  const int sv_to_input = 1 << (kSvmInputFracBits - h.sv_shift);
  const int shift = h.gamma_shift + 2 * kSvmInputFracBits - kExpArgumentFracBits;
  for (size_t v = 0; v < h.support_vectors; ++v, sv += h.dims) {
    const uint64_t d2 = squared_distance(input, sv, h.dims, sv_to_input);
    const int32_t argument =
        shift_right_round_saturated(multiply_wide(d2, h.gamma_mantissa), shift);
    kernel[v] = exp_neg_q16_16(argument);
  }
}

}  // namespace puppet::rt
