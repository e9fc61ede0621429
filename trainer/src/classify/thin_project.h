// What the trainer says when a project is thin, before the model is written: a class with
// too few recorded examples, a class whose examples are all one person's, and pairs of
// classes the data cannot tell apart (the cross-validated frames of one are answered as the
// other), with the pair, the figures and where their mean poses differ.
#pragma once

#include <string>
#include <vector>

#include "classify/scores.h"
#include "classify/training_set.h"

namespace puppet::trainer {

struct ThinSettings {
  std::size_t min_examples = 3;  // recorded examples a class should have
  double confusion = 0.25;       // share of a class's held-out frames answered as another
};

// `table`: the training rows (augmented copies are not counted as examples); `cross_validated`:
// the held-out frames of the classifier's own cross-validation (nullptr: none ran).
std::vector<std::string> thin_project_warnings(const FeatureTable& table,
                                               const std::vector<std::string>& class_names,
                                               int idle_class, const Confusion* cross_validated,
                                               const ThinSettings& settings = {});

}  // namespace puppet::trainer
