// The class examples as the classifier learns from them: each at the model rate, its
// labelled frames labelled, up to `warmup_s` of the motion before a segment kept (labelled
// -1) so the features have their history when the labelled part begins, as they would at
// run time.
#pragma once

#include <vector>

#include "classify/training_set.h"
#include "training/project_data.h"

namespace puppet::trainer {

struct SequenceOptions {
  double fps = 30;        // the model rate
  double warmup_s = 2.0;  // motion kept before a segment, unlabelled
};

std::vector<LabelledSequence> class_sequences(const std::vector<ExampleMotion>& examples,
                                              const SequenceOptions& options = {});

}  // namespace puppet::trainer
