// FeatureJob's second half (the trainer's FeatureExtractor::compute and its ring buffer): the
// window statistics of the current pose and the samples, and the samples' bookkeeping.
// Private to the job; features_job.h documents the formats.
#pragma once

#include "jobs/features_job.h"

namespace puppet::rt {

// The current pose and root as a ring sample (directions rounded to Q14).
FeatureSample current_sample(const FeatureState& state);

// All kFeatureCount features of the current frame, from the state (pose, root, heading,
// size) and the K samples, the oldest at state.next_sample.
void window_features(const FeatureState& state, const FeatureSample* samples, size_t count,
                     q24_t* out);

}  // namespace puppet::rt
