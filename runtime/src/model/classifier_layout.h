// The classifier section's layout (models/FORMAT.md, section 12): FeatureParams,
// SwitchParams and ClassifierHeader, then the tables of classify_job.h in its order, each on
// a 4-byte boundary (the int16 tables zero-padded to a multiple of 4 bytes):
//   factors int32[scaled_dims], selection uint16[dims] (selection only), matrix
//   int16[dims][input_dims] (PCA only), offsets int32[dims], classes ClassRecord[classes],
//   support vectors int16[n][dims], coefficients int16[classes - 1][n], rho int32[pairs].
// The table sizes follow from the header, so the layout is read from the header alone; the
// writer (the trainer's export) and the reader (check_classifier.cpp) share this code.
#pragma once

#include <stdint.h>

#include "jobs/classify_job.h"
#include "jobs/switch_job.h"

namespace puppet::rt::model {

// Byte offsets of each part from the section's start.
struct ClassifierLayout {
  uint64_t features, switching, header;
  uint64_t factors, selection, matrix, offsets, classes, support_vectors, coefficients, rho;
  uint64_t total;  // the section's size
};

constexpr uint64_t kClassifierFixedBytes =
    sizeof(FeatureParams) + sizeof(SwitchParams) + sizeof(ClassifierHeader);

// From a header whose counts are any uint16 values (the sums fit uint64).
ClassifierLayout classifier_layout(const ClassifierHeader& header);

}  // namespace puppet::rt::model
