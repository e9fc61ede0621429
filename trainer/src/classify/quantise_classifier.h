// The trained classifier (classifier.h) as the runtime's fixed-point jobs read it: the
// records and tables of runtime/src/jobs/features_job.h, classify_job.h and switch_job.h,
// in memory, by the rules those headers give (round to nearest; one shift per table, the
// largest its type allows). The model writer stores them as they are; model_cost.h's
// model_section_bytes counts exactly these bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "classify/classifier.h"
#include "jobs/classify_job.h"
#include "jobs/features_job.h"
#include "jobs/switch_job.h"

namespace puppet::trainer {

struct QuantisedClassifier {
  rt::FeatureParams features{};
  rt::ClassifierHeader header{};
  std::vector<std::int32_t> factors;
  std::vector<std::uint16_t> selection;
  std::vector<std::int16_t> matrix;
  std::vector<std::int32_t> offsets;
  std::vector<rt::ClassRecord> classes;
  std::vector<std::int16_t> support_vectors;
  std::vector<std::int16_t> coefficients;
  std::vector<std::int32_t> rho;
  rt::SwitchParams switching{};
  // Features whose svm-scale factor was limited (a training range narrower than 2^-12 of
  // the feature's magnitude, classify_job.h): the runtime scales them less than the trainer.
  std::size_t limited_factors = 0;

  // Spans into the vectors above (valid while this object lives and is not changed).
  rt::ClassifierModel view() const;
  // The section as stored: every record and table, int16 tables padded to 4 bytes.
  std::size_t section_bytes() const;
};

// Each field rounded to the nearest integer (features_job.h gives the rule per field).
// Throws std::invalid_argument for settings the record cannot hold.
rt::FeatureParams quantise_feature_settings(const FeatureSettings& settings);
// The margin rounded up to Q16.16 (switch_job.h: the comparison then agrees exactly).
rt::SwitchParams quantise_switching(const SwitchingRule& rule, int start_class);
// Throws std::invalid_argument when a count, label or shift is outside what the records hold
// (more than 65535 support vectors, a decision value's scale past int32, ...).
QuantisedClassifier quantise_classifier(const TrainedClassifier& classifier);

}  // namespace puppet::trainer
