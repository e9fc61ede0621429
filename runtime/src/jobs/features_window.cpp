#include "jobs/features_window.h"

#include "fixed/bits.h"
#include "fixed/reciprocal.h"
#include "jobs/features_body.h"

namespace puppet::rt {

namespace {

constexpr size_t kPose = kFeaturePoseValues;
constexpr int kToQ30 = 30 - kSampleFracBits;  // a sample's direction to q30
constexpr int kQ30ToFeature = 30 - kFeatureFracBits;
constexpr int64_t kSampleToQ30 = int64_t{1} << kToQ30;

uint64_t magnitude64(int64_t v) {
  const uint64_t u = static_cast<uint64_t>(v);
  return v < 0 ? 0u - u : u;
}

// A length in mm * 2^15 (|v| < 2^31) in body sizes, q24_t: v / s with the reciprocal of the
// size in Q32 (1 / s_mm = inverse / 2^32), rounded once and saturated.
q24_t in_body_sizes(int64_t v, uint32_t inverse_size_q32) {
  const uint64_t m = magnitude64(v) * inverse_size_q32;  // below 2^63
  const uint64_t q = (m >> 23) + ((m >> 22) & 1u);
  return signed_saturated(q, v < 0);
}

// A camera-space vector in half millimetres (|.| < 2^16 n, n < 2^9) in the body frame, in
// mm * 2^15 (half millimetres * 2^14): one rounding of each turned component.
void turned_step(const FeatureState& state, const int32_t* v, int64_t* out) {
  turn_to_body_q14(state, v[0], v[2], &out[0], &out[2]);
  out[1] = int64_t{v[1]} * (int64_t{1} << 14);
}

void pose_blocks(const FeatureState& state, const FeatureSample* samples, size_t count,
                 const FeatureSample& oldest, q24_t* out) {
  const uint32_t n = static_cast<uint32_t>(count + 1);  // the current frame and the samples
  for (size_t i = 0; i < kPose; ++i) {
    const int64_t p = state.pose[i];
    int64_t total = p;
    for (size_t k = 0; k < count; ++k) total += samples[k].direction[i] * kSampleToQ30;
    const int64_t mean = rounded_quotient(total, n);  // q30
    uint64_t spread = magnitude64(p - mean);
    for (size_t k = 0; k < count; ++k)
      spread += magnitude64(samples[k].direction[i] * kSampleToQ30 - mean);
    const int64_t motion = p - oldest.direction[i] * kSampleToQ30;
    // Each quotient is rounded once from the exact sum.
    out[i] = static_cast<q24_t>(shift_right_round(p, kQ30ToFeature));
    out[kPose + i] = static_cast<q24_t>(rounded_quotient(total, n << kQ30ToFeature));
    out[2 * kPose + i] = static_cast<q24_t>(shift_right_round(motion, kQ30ToFeature));
    out[3 * kPose + i] = static_cast<q24_t>(divide_rounded(spread, n << kQ30ToFeature));
  }
}

void root_blocks(const FeatureState& state, const FeatureSample* samples, size_t count,
                 const FeatureSample& oldest, q24_t* out) {
  const int32_t n = static_cast<int32_t>(count + 1);
  // 1 / s in Q32; a size under 1 mm (never reached by a body) saturates it.
  const uint32_t inverse_size = divide_rounded(uint64_t{1} << 48, state.size_q16);
  int32_t total[3];
  for (int a = 0; a < 3; ++a) {
    total[a] = state.root2[a];
    for (size_t k = 0; k < count; ++k) total[a] += samples[k].root2[a];
  }
  const int32_t step[3] = {state.root2[0] - oldest.root2[0], state.root2[1] - oldest.root2[1],
                           state.root2[2] - oldest.root2[2]};
  int64_t motion[3];
  turned_step(state, step, motion);
  // Spread about the mean root (total / n) kept exact: each root r as n r - total, in half
  // millimetres times n, so the sum of magnitudes is divided by n^2 once at the end.
  uint64_t spread[3] = {0, 0, 0};
  for (size_t k = 0; k <= count; ++k) {
    int32_t d[3];
    for (int a = 0; a < 3; ++a)
      d[a] = n * (k < count ? samples[k].root2[a] : state.root2[a]) - total[a];
    int64_t turned[3];
    turned_step(state, d, turned);
    for (int a = 0; a < 3; ++a) spread[a] += magnitude64(turned[a]);
  }
  const uint32_t n_squared = static_cast<uint32_t>(n * n);
  for (int a = 0; a < 3; ++a) {
    out[a] = in_body_sizes(motion[a], inverse_size);
    out[3 + a] = in_body_sizes(int64_t{divide_rounded(spread[a], n_squared)}, inverse_size);
  }
}

}  // namespace

FeatureSample current_sample(const FeatureState& state) {
  FeatureSample s;
  for (size_t i = 0; i < kPose; ++i)
    s.direction[i] = static_cast<int16_t>(shift_right_round(state.pose[i], kToQ30));
  // Coordinates below 2^14 keep the sum of the two hips within int16.
  for (int a = 0; a < 3; ++a) s.root2[a] = static_cast<int16_t>(state.root2[a]);
  return s;
}

void window_features(const FeatureState& state, const FeatureSample* samples, size_t count,
                     q24_t* out) {
  const FeatureSample& oldest = samples[state.next_sample];
  pose_blocks(state, samples, count, oldest, out);
  root_blocks(state, samples, count, oldest, out + 4 * kPose);
}

}  // namespace puppet::rt
