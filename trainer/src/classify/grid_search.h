// The cross-validation behind train_classifier: each fold's chain prepared once (scaling,
// reduction, reduced training set, held-out inputs), then scored for any SVM parameters.
// The score is the balanced accuracy (mean recall per class) of the held-out frames, so a
// class with many frames (idle, typically) does not outweigh the others.
#pragma once

#include <vector>

#include "classify/folds.h"
#include "classify/model_fit.h"
#include "classify/progress.h"
#include "classify/scores.h"
#include "classify/switching.h"
#include "classify/training_set.h"

namespace puppet::trainer {

struct PreparedFold {
  PreparedChain chain;
  std::vector<std::size_t> test_rows;    // every held-out row (table indices)
  Eigen::MatrixXd test_x;                // their SVM inputs
  std::vector<std::size_t> search_rows;  // positions in test_rows the grid search scores
};

std::vector<PreparedFold> prepare_folds(const FeatureTable& table, const Folds& folds,
                                        const ChainShape& shape, std::size_t search_frame_step);

// gamma_factor multiplies each fold's reference gamma unless `fixed_gamma` is given.
struct FoldParams {
  SvmParams svm;
  double gamma_factor = 1;
  std::optional<double> fixed_gamma;
};

SvmParams fold_params(const FoldParams& params, const PreparedFold& fold);

// The held-out frames the grid search scores, answered by each fold's SVM.
Confusion fold_confusion(const std::vector<PreparedFold>& folds, const FeatureTable& table,
                         std::size_t classes, const FoldParams& params);
// Their balanced accuracy.
double score_folds(const std::vector<PreparedFold>& folds, const FeatureTable& table,
                   std::size_t classes, const FoldParams& params);

// Every held-out frame's decision, grouped by example in table order, with its true class:
// what tune_switching takes.
void held_out_decisions(const std::vector<PreparedFold>& folds, const FeatureTable& table,
                        std::size_t classes, const FoldParams& params,
                        std::vector<std::vector<FrameDecision>>& decisions,
                        std::vector<std::vector<int>>& truth);

}  // namespace puppet::trainer
