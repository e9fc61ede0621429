#include "fixed/bits.h"
#include "jobs/classify_stages.h"

namespace puppet::rt {

void scale_features(const ClassifierModel& model, const q24_t* features, int32_t* scaled) {
  const ClassifierHeader& h = *model.header;
  const bool selected = h.reduction == static_cast<uint8_t>(ReductionKind::Selection);
  // q24 * raw / 2^factor_shift, to Q16.16: |x * f| <= 2^62.
  const int shift = h.factor_shift + kFeatureFracBits - kScaledFracBits;
  for (size_t j = 0; j < h.scaled_dims; ++j) {
    const q24_t x = features[selected ? model.selection[j] : j];
    scaled[j] = saturate32(shift_right_round(int64_t{x} * model.factors[j], shift));
  }
}

void reduce_features(const ClassifierModel& model, const int32_t* scaled, int32_t* input) {
  const ClassifierHeader& h = *model.header;
  const int64_t offset_to_input = int64_t{1} << (kSvmInputFracBits - h.offset_shift);
  if (h.reduction != static_cast<uint8_t>(ReductionKind::Pca)) {
    // The selected (or all) scaled features, centred by the folded svm-scale offset.
    for (size_t i = 0; i < h.dims; ++i) {
      const int64_t y = int64_t{scaled[i]} * (int64_t{1} << (kSvmInputFracBits - kScaledFracBits));
      input[i] = saturate32(y + model.offsets[i] * offset_to_input);
    }
    return;
  }
  // M s: int16 * int32 products below 2^46, at most 2^16 of them.
  const int shift = h.matrix_shift + kScaledFracBits - kSvmInputFracBits;
  const int16_t* row = model.matrix.data;
  for (size_t i = 0; i < h.dims; ++i, row += h.input_dims) {
    int64_t sum = 0;
    for (size_t j = 0; j < h.input_dims; ++j) sum += int64_t{row[j]} * scaled[j];
    input[i] = saturate32(shift_right_round(sum, shift) + model.offsets[i] * offset_to_input);
  }
}

}  // namespace puppet::rt
