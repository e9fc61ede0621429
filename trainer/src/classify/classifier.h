// Step 3 of the method: the motion classifier (docs/classifier.md). C-SVC through libsvm,
// RBF by default, on the features of features.h, scaled as svm-scale does, reduced in
// dimensions and in support vectors to meet a cost budget (model_cost.h), with C and gamma
// chosen by cross-validation (by subject when subjects are known) and the runtime's
// switching rule (switching.h) set or tuned on the cross-validated predictions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "classify/augment.h"
#include "classify/dimension_reduction.h"
#include "classify/feature_scaling.h"
#include "classify/features.h"
#include "classify/model_cost.h"
#include "classify/progress.h"
#include "classify/svm_model.h"
#include "classify/switching.h"
#include "classify/training_set.h"
#include "project/project.h"

namespace puppet::trainer {

struct ClassifierSettings {
  FeatureSettings features;
  formats::ClassifierBudget budget = default_classifier_budget();
  KernelKind kernel = KernelKind::Rbf;
  std::optional<double> c;      // fixed C; default: cross-validated over c_grid
  std::optional<double> gamma;  // fixed gamma (the SVM's input space); default: cross-validated
  formats::CrossValidation cross_validation = formats::CrossValidation::BySubject;
  std::size_t folds = 5;
  bool class_weights = true;  // C scaled by n / (classes * n_class)
  ReductionKind reduction = ReductionKind::Pca;
  // Dimensions the SVM sees; default: the best of dims_grid by cross-validation (at the C
  // and gamma found for its first entry), among those the budget allows (default_dims).
  std::optional<std::size_t> dims;
  std::vector<std::size_t> dims_grid = {16, 12, 24};
  // The switching rule; a field left empty is tuned on the cross-validated predictions.
  std::optional<std::size_t> switch_frames;
  std::optional<double> rejection_margin;
  int idle_class = -1;  // class index of the idle class (the switch starts there), -1: none
  // Copies of the training examples (augment.h); the mirror class of each class (empty: each
  // its own), which a mirrored copy is labelled with.
  AugmentSettings augment;
  std::vector<int> mirror_class;

  std::vector<double> c_grid = {0.5, 2, 8, 32, 128};
  std::vector<double> gamma_grid = {0.25, 0.5, 1, 2, 4};  // times gamma_reference (model_fit.h)
  std::size_t search_frame_step = 3;  // the grid search scores every n-th held-out frame
  // The grid search and the final model train on k-means centres: this many per support
  // vector allowed, but at most max_training_points (an unbudgeted model too).
  double points_per_support_vector = 1;
  std::size_t max_training_points = 2000;
  unsigned seed = 1;
};

// The settings a project asks for (window, budget, kernel, C, gamma, cross-validation,
// folds, switching rule; the budget defaults when the project has none).
ClassifierSettings settings_from_project(const formats::ProjectClassifier& project);

// The dimensions the search may try: the dims_grid entries (or dims when fixed) under which
// the budget still keeps kMinSupportVectorsPerClass support vectors per class; when none
// does, the largest count below the first entry that does (at least 2).
constexpr std::size_t kMinSupportVectorsPerClass = 8;
std::vector<std::size_t> candidate_dims(const ClassifierSettings& settings, std::size_t input_dims,
                                        std::size_t classes);

struct GridPoint {
  double c = 0;
  double gamma_factor = 0;  // times the reference gamma
  double score = 0;         // balanced accuracy of the held-out frames
};

struct DimsScore {
  std::size_t dims = 0;
  double score = 0;  // balanced accuracy at the chosen C and gamma
};

struct SearchReport {
  bool searched = false;    // false: C and gamma were both fixed
  bool by_subject = false;  // the folds held out subjects (else whole examples)
  std::size_t folds = 0;
  std::vector<GridPoint> grid;  // at the first candidate dimension count
  std::vector<DimsScore> dims;  // every candidate tried
  double best_score = 0;
  bool switching_tuned = false;
};

struct TrainedClassifier {
  std::vector<std::string> class_names;
  int idle_class = -1;
  FeatureSettings feature_settings;  // the extractor the runtime must repeat
  FeatureScaling scaling;
  DimensionReduction reduction;
  SvmModel svm;
  double c = 0;
  double gamma = 0;
  SwitchingRule switching;
  ClassifierCost cost;
  SearchReport search;
  std::size_t training_rows = 0;    // labelled frames with a body
  std::size_t training_points = 0;  // what the SVM trained on (k-means centres)
  // What the trainer says when the project is thin (thin_project.h), before a model is used.
  std::vector<std::string> warnings;

  // The scaled and reduced input the SVM sees.
  Eigen::VectorXd svm_input(const std::vector<double>& features) const;
  // The class index, as svm_predict on svm_input gives it; the decision values in libsvm's
  // order (SvmModel::predict).
  int predict(const std::vector<double>& features,
              std::vector<double>* decision_values = nullptr) const;
  // predict as the switching rule wants it (switching.h).
  FrameDecision decide(const std::vector<double>& features) const;
};

// Augments the sequences as settings.augment says, then trains on all of them. Throws
// std::invalid_argument when no sequence has a labelled frame with a body, a label is out of
// range, or the budget cannot hold a model at all.
TrainedClassifier train_classifier(const std::vector<LabelledSequence>& sequences,
                                   const std::vector<std::string>& class_names,
                                   const ClassifierSettings& settings,
                                   const ProgressFn& progress = {});

// The same on features already computed (with settings.features), augmented rows included:
// evaluation reuses them.
TrainedClassifier train_classifier_on_table(const FeatureTable& table,
                                            const std::vector<std::string>& class_names,
                                            const ClassifierSettings& settings,
                                            const ProgressFn& progress = {});

}  // namespace puppet::trainer
