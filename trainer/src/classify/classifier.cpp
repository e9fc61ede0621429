#include "classify/classifier.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "classify/grid_search.h"
#include "classify/thin_project.h"

namespace puppet::trainer {

namespace {

std::size_t distinct_labels(const std::vector<int>& labels) {
  return std::set<int>(labels.begin(), labels.end()).size();
}

void check_labels(const FeatureTable& table, std::size_t classes) {
  if (table.rows() == 0) throw std::invalid_argument("classifier: no labelled frame with a body");
  for (int label : table.label) {
    if (label < 0 || static_cast<std::size_t>(label) >= classes) {
      throw std::invalid_argument("classifier: label " + std::to_string(label) +
                                  " is not one of the " + std::to_string(classes) + " classes");
    }
  }
}

// The chain's shape at `dims`: as many k-means centres as the budget allows support vectors
// (points_per_support_vector each), at most max_training_points.
ChainShape shape_at(const ClassifierSettings& s, std::size_t dims, std::size_t input_dims,
                    std::size_t classes, std::size_t& max_sv) {
  max_sv = max_support_vectors(s.budget, s.reduction, input_dims, dims, classes);
  if (max_sv < std::max<std::size_t>(classes, 2)) {
    throw std::invalid_argument("classifier: the budget (" + describe_budget(s.budget) +
                                ") cannot hold one support vector per class at " +
                                std::to_string(dims) + " dimensions");
  }
  std::size_t points = s.max_training_points;
  if (max_sv != kNoLimit) {
    points = std::min(points, static_cast<std::size_t>(std::ceil(s.points_per_support_vector *
                                                                 static_cast<double>(max_sv))));
  }
  return ChainShape{s.reduction, dims, points, s.seed};
}

FoldParams params_of(const ClassifierSettings& s, double c, double gamma_factor) {
  FoldParams p;
  p.svm.kernel = s.kernel;
  p.svm.c = c;
  p.svm.class_weights = s.class_weights;
  p.gamma_factor = gamma_factor;
  p.fixed_gamma = s.gamma;
  return p;
}

// C and gamma over the grid (a fixed one is not searched); the best by balanced accuracy,
// the earlier grid point on a tie.
FoldParams search_grid(const ClassifierSettings& s, const std::vector<PreparedFold>& folds,
                       const FeatureTable& table, std::size_t classes, SearchReport& report_out,
                       const ProgressFn& progress) {
  const std::vector<double> cs = s.c ? std::vector<double>{*s.c} : s.c_grid;
  const bool fixed_gamma = s.gamma || s.kernel == KernelKind::Linear;
  const std::vector<double> gs = fixed_gamma ? std::vector<double>{1} : s.gamma_grid;
  FoldParams best = params_of(s, cs.front(), gs.front());
  double best_score = -1;
  std::size_t done = 0;
  for (double c : cs) {
    for (double g : gs) {
      report(progress, "grid search", done++, cs.size() * gs.size());
      const FoldParams p = params_of(s, c, g);
      const double score = score_folds(folds, table, classes, p);
      report_out.grid.push_back({c, g, score});
      if (score > best_score) {
        best_score = score;
        best = p;
      }
    }
  }
  report(progress, "grid search", done, done);
  report_out.searched = true;
  report_out.best_score = best_score;
  return best;
}

}  // namespace

ClassifierSettings settings_from_project(const formats::ProjectClassifier& project) {
  ClassifierSettings s;
  s.features.window = project.window;
  // Kind::None means the project gave no budget: the default applies ("none" is Unlimited).
  if (project.budget.kind != formats::ClassifierBudget::Kind::None) s.budget = project.budget;
  s.kernel = project.kernel == formats::SvmKernel::Linear ? KernelKind::Linear : KernelKind::Rbf;
  s.c = project.c;
  s.gamma = project.gamma;
  s.cross_validation = project.cross_validation;
  s.folds = project.folds;
  s.switch_frames = project.switch_frames;
  s.rejection_margin = project.rejection_margin;
  if (project.augment_mirror) {
    s.augment.mirror = *project.augment_mirror == formats::AugmentMirror::All;
    s.augment.mirror_paired = *project.augment_mirror == formats::AugmentMirror::Paired;
  }
  s.augment.tempo = project.augment_tempo.value_or(s.augment.tempo);
  s.augment.size = project.augment_size.value_or(s.augment.size);
  s.augment.tilt_deg = project.augment_tilt.value_or(s.augment.tilt_deg);
  s.augment.amplitude = project.augment_amplitude.value_or(s.augment.amplitude);
  s.augment.noise_mm = project.augment_noise.value_or(s.augment.noise_mm);
  return s;
}

std::vector<std::size_t> candidate_dims(const ClassifierSettings& settings, std::size_t input_dims,
                                        std::size_t classes) {
  if (settings.reduction == ReductionKind::None) return {input_dims};
  auto fits = [&](std::size_t d) {
    return max_support_vectors(settings.budget, settings.reduction, input_dims, d, classes) >=
           kMinSupportVectorsPerClass * classes;
  };
  const std::vector<std::size_t> wanted =
      settings.dims ? std::vector<std::size_t>{*settings.dims} : settings.dims_grid;
  std::vector<std::size_t> out;
  for (std::size_t d : wanted) {
    d = std::min(d, input_dims);
    if (fits(d) && std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
  }
  if (out.empty()) {
    std::size_t d = std::min(wanted.empty() ? std::size_t{16} : wanted.front(), input_dims);
    while (d > 2 && !fits(d)) --d;
    out.push_back(d);
  }
  return out;
}

Eigen::VectorXd TrainedClassifier::svm_input(const std::vector<double>& features) const {
  const Eigen::Map<const Eigen::VectorXd> raw(features.data(),
                                              static_cast<Eigen::Index>(features.size()));
  return reduction.apply(scaling.apply(Eigen::VectorXd(raw)));
}

int TrainedClassifier::predict(const std::vector<double>& features,
                               std::vector<double>* decision_values) const {
  return svm.predict(svm_input(features), decision_values);
}

FrameDecision TrainedClassifier::decide(const std::vector<double>& features) const {
  std::vector<double> values;
  const int winner = predict(features, &values);
  return frame_decision(svm, class_names.size(), winner, values);
}

TrainedClassifier train_classifier(const std::vector<LabelledSequence>& sequences,
                                   const std::vector<std::string>& class_names,
                                   const ClassifierSettings& settings, const ProgressFn& progress) {
  report(progress, "features", 0, 1);
  const FeatureTable table = build_feature_table(
      augment_sequences(sequences, settings.augment, settings.mirror_class), settings.features);
  report(progress, "features", 1, 1);
  return train_classifier_on_table(table, class_names, settings, progress);
}

TrainedClassifier train_classifier_on_table(const FeatureTable& table,
                                            const std::vector<std::string>& class_names,
                                            const ClassifierSettings& s,
                                            const ProgressFn& progress) {
  const std::size_t k = class_names.size();
  check_labels(table, k);
  const auto input_dims = static_cast<std::size_t>(table.x.cols());
  const std::size_t present = distinct_labels(table.label);
  const std::vector<std::size_t> dims = candidate_dims(s, input_dims, present);

  TrainedClassifier out;
  out.class_names = class_names;
  out.idle_class = s.idle_class;
  out.feature_settings = s.features;
  out.training_rows = table.rows();

  // Cross-validation: C and gamma at the first dimension count, then the other counts at
  // those; the folds of the chosen count stay for tuning the switching rule.
  std::size_t max_sv = 0;
  ChainShape shape = shape_at(s, dims.front(), input_dims, present, max_sv);
  FoldParams best = params_of(s, s.c.value_or(s.c_grid.front()), s.gamma_grid.front());
  const bool search = !s.c || !s.gamma || dims.size() > 1;
  const bool tune = !s.switch_frames || !s.rejection_margin;
  std::vector<PreparedFold> folds;
  if (search || tune) {
    const Folds split = make_folds(table, s.cross_validation, s.folds, s.seed);
    out.search.by_subject = split.by_subject;
    out.search.folds = split.size();
    report(progress, "preparing folds", 0, dims.size());
    folds = prepare_folds(table, split, shape, s.search_frame_step);
    if (!s.c || !s.gamma) best = search_grid(s, folds, table, k, out.search, progress);
    if (dims.size() > 1) {
      double best_score = score_folds(folds, table, k, best);
      out.search.dims.push_back({dims.front(), best_score});
      for (std::size_t i = 1; i < dims.size(); ++i) {
        report(progress, "preparing folds", i, dims.size());
        std::size_t other_max = 0;
        const ChainShape other = shape_at(s, dims[i], input_dims, present, other_max);
        std::vector<PreparedFold> other_folds =
            prepare_folds(table, split, other, s.search_frame_step);
        const double score = score_folds(other_folds, table, k, best);
        out.search.dims.push_back({dims[i], score});
        if (score > best_score) {
          best_score = score;
          shape = other;
          max_sv = other_max;
          folds = std::move(other_folds);
        }
      }
      out.search.best_score = best_score;
    }
  }

  if (!folds.empty()) {
    const Confusion cv = fold_confusion(folds, table, k, best);
    out.warnings = thin_project_warnings(table, class_names, s.idle_class, &cv);
  } else {
    out.warnings = thin_project_warnings(table, class_names, s.idle_class, nullptr);
  }

  // The final model on every row: fewer centres until the support vectors fit the budget
  // (with one centre per allowed support vector they always do).
  report(progress, "final model", 0, 1);
  PreparedChain chain;
  for (int attempt = 0;; ++attempt) {
    chain = prepare_chain(table.x, table.label, shape);
    out.gamma = s.kernel == KernelKind::Linear
                    ? 0
                    : best.fixed_gamma.value_or(best.gamma_factor * chain.gamma_reference);
    SvmParams p = best.svm;
    p.gamma = out.gamma;
    out.svm = train_svm(chain.train_x, chain.train_y, p);
    if (out.svm.support_vectors() <= max_sv) break;
    if (attempt >= 6 || shape.training_points <= max_sv) {
      shape.training_points = max_sv;
    } else {
      shape.training_points = std::max(
          max_sv, static_cast<std::size_t>(0.95 * static_cast<double>(shape.training_points) *
                                           static_cast<double>(max_sv) /
                                           static_cast<double>(out.svm.support_vectors())));
    }
  }
  out.c = best.svm.c;
  out.scaling = chain.scaling;
  out.reduction = chain.reduction;
  out.training_points = static_cast<std::size_t>(chain.train_x.rows());
  out.cost = classifier_cost(s.reduction, input_dims, out.reduction.output_dims(),
                             out.svm.support_vectors(), out.svm.classes());
  report(progress, "final model", 1, 1);

  out.switching.switch_frames = s.switch_frames.value_or(out.switching.switch_frames);
  out.switching.rejection_margin = s.rejection_margin.value_or(out.switching.rejection_margin);
  if (tune) {
    report(progress, "switching rule", 0, 1);
    std::vector<std::vector<FrameDecision>> decisions;
    std::vector<std::vector<int>> truth;
    held_out_decisions(folds, table, k, best, decisions, truth);
    out.switching =
        tune_switching(decisions, truth, k, s.idle_class, {s.switch_frames, s.rejection_margin});
    out.search.switching_tuned = true;
    report(progress, "switching rule", 1, 1);
  }
  return out;
}

}  // namespace puppet::trainer
