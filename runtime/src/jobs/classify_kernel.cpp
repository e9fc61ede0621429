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

// The same sum when no difference can pass the clamp: every |y| and |sv * sv_to_input| is
// below 2^30, so |diff| < 2^31 and each square is below 2^62. Sixteen such squares can pass
// 2^64, so the sum saturates once, at the end: the terms are non-negative, so that equals
// saturating at every step.
uint64_t squared_distance_unclamped(const int32_t* y, const int16_t* sv, size_t dims,
                                    int sv_to_input) {
  uint64_t sum = 0;
  uint64_t carries = 0;  // how many times the sum wrapped past 2^64
  for (size_t d = 0; d < dims; ++d) {
    const int64_t diff = int64_t{y[d]} - int64_t{sv[d]} * sv_to_input;
    const uint64_t square = static_cast<uint64_t>(diff * diff);
    sum += square;
    carries += sum < square;
  }
  return carries != 0 ? UINT64_MAX : sum;
}

// True when every input value lies strictly within +-2^30.
bool within_2_30(const int32_t* y, size_t dims) {
  constexpr int32_t kLimit = int32_t{1} << 30;
  for (size_t d = 0; d < dims; ++d) {
    if (y[d] >= kLimit || y[d] <= -kLimit) return false;
  }
  return true;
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
  const int sv_shift_to_input = kSvmInputFracBits - h.sv_shift;
  const int sv_to_input = 1 << sv_shift_to_input;
  const int shift = h.gamma_shift + 2 * kSvmInputFracBits - kExpArgumentFracBits;
  // |sv| <= 2^15, so sv * 2^(24 - sv_shift) stays within 2^30 from sv_shift 9 on (the
  // trainer's scale keeps support vectors well inside +-128 in Q24); inputs that large are
  // features far outside anything seen in training.
  const bool unclamped = sv_shift_to_input <= 15 && within_2_30(input, h.dims);
  for (size_t v = 0; v < h.support_vectors; ++v, sv += h.dims) {
    const uint64_t d2 = unclamped ? squared_distance_unclamped(input, sv, h.dims, sv_to_input)
                                  : squared_distance(input, sv, h.dims, sv_to_input);
    const int32_t argument =
        shift_right_round_saturated(multiply_wide(d2, h.gamma_mantissa), shift);
    kernel[v] = exp_neg_q16_16(argument);
  }
}

}  // namespace puppet::rt
