#include "classify/grid_search.h"

#include <algorithm>

#include "classify/scores.h"

namespace puppet::trainer {

std::vector<PreparedFold> prepare_folds(const FeatureTable& table, const Folds& folds,
                                        const ChainShape& shape, std::size_t search_frame_step) {
  std::vector<PreparedFold> out;
  for (std::size_t f = 0; f < folds.size(); ++f) {
    const FeatureTable train = select_rows(table, folds.train[f]);
    PreparedFold p;
    p.chain = prepare_chain(train.x, train.label, shape);
    p.test_rows = folds.test[f];
    p.test_x = p.chain.svm_input_rows(select_rows(table, p.test_rows).x);
    for (std::size_t i = 0; i < p.test_rows.size();
         i += std::max<std::size_t>(1, search_frame_step)) {
      p.search_rows.push_back(i);
    }
    out.push_back(std::move(p));
  }
  return out;
}

SvmParams fold_params(const FoldParams& params, const PreparedFold& fold) {
  SvmParams p = params.svm;
  p.gamma =
      params.fixed_gamma ? *params.fixed_gamma : params.gamma_factor * fold.chain.gamma_reference;
  return p;
}

double score_folds(const std::vector<PreparedFold>& folds, const FeatureTable& table,
                   std::size_t classes, const FoldParams& params) {
  return fold_confusion(folds, table, classes, params).balanced_accuracy();
}

Confusion fold_confusion(const std::vector<PreparedFold>& folds, const FeatureTable& table,
                         std::size_t classes, const FoldParams& params) {
  Confusion confusion(classes);
  for (const PreparedFold& p : folds) {
    const SvmModel m = train_svm(p.chain.train_x, p.chain.train_y, fold_params(params, p));
    for (std::size_t i : p.search_rows) {
      confusion.add(table.label[p.test_rows[i]],
                    m.predict(p.test_x.row(static_cast<Eigen::Index>(i)).transpose()));
    }
  }
  return confusion;
}

void held_out_decisions(const std::vector<PreparedFold>& folds, const FeatureTable& table,
                        std::size_t classes, const FoldParams& params,
                        std::vector<std::vector<FrameDecision>>& decisions,
                        std::vector<std::vector<int>>& truth) {
  for (const PreparedFold& p : folds) {
    const SvmModel m = train_svm(p.chain.train_x, p.chain.train_y, fold_params(params, p));
    int sequence = -1;
    for (std::size_t i = 0; i < p.test_rows.size(); ++i) {
      const std::size_t r = p.test_rows[i];
      if (table.sequence[r] != sequence) {
        sequence = table.sequence[r];
        decisions.emplace_back();
        truth.emplace_back();
      }
      std::vector<double> values;
      const int winner = m.predict(p.test_x.row(static_cast<Eigen::Index>(i)).transpose(), &values);
      decisions.back().push_back(frame_decision(m, classes, winner, values));
      truth.back().push_back(table.label[r]);
    }
  }
}

}  // namespace puppet::trainer
