// ClassifyJob's stages (classify_job.h documents the formulas and formats). Private to the
// job; each takes a validated model.
#pragma once

#include <stdint.h>

#include "jobs/classify_job.h"

namespace puppet::rt {

// features -> scaled (Q16.16) -> SVM input (Q24).
void scale_features(const ClassifierModel& model, const q24_t* features, int32_t* scaled);
void reduce_features(const ClassifierModel& model, const int32_t* scaled, int32_t* input);

// The kernel against every support vector: q30 (RBF) or Q24 (linear).
void kernel_values(const ClassifierModel& model, const int32_t* input, int32_t* kernel);

// The one-vs-one decision values (Q16.16, pair order) and the winner's model position.
uint16_t vote(const ClassifierModel& model, const int32_t* kernel, int32_t* decision_values,
              uint16_t* votes);

}  // namespace puppet::rt
