// The cost budget (classify/model_cost.h): the byte formula, and `train_classifier` meeting
// byte and support-vector x dimension budgets by reducing dimensions and support vectors.
#include <catch2/catch.hpp>

#include "classify/classifier.h"
#include "classify_fixtures.h"

using namespace puppet;
using namespace puppet::trainer;
using Kind = formats::ClassifierBudget::Kind;

namespace {

formats::ClassifierBudget budget(Kind kind, std::uint64_t limit) {
  formats::ClassifierBudget b;
  b.kind = kind;
  b.limit = limit;
  return b;
}

const std::vector<LabelledSequence>& training_set() {
  static const auto set = test::synthetic_training_set(3, 2, 75, 10, 11);
  return set;
}

TrainedClassifier train(const formats::ClassifierBudget& b) {
  ClassifierSettings s;
  s.budget = b;
  s.switch_frames = 3;
  s.rejection_margin = 0.1;
  return train_classifier(training_set(), test::synthetic_class_names(), s);
}

}  // namespace

TEST_CASE("cost: the model section's bytes, term by term") {
  // PCA from 138 features to 16 dimensions, 200 support vectors, 9 classes.
  const std::size_t pca = 24 + 20 + 8              // header, feature params, switching rule
                          + 4 * 138                // scaling: an int32 factor per feature
                          + 2 * 16 * 138 + 4 * 16  // projection matrix and offsets
                          + 4 * 9                  // class table
                          + 2 * 200 * 16           // support vectors
                          + 2 * 200 * 8            // coefficients, k - 1 per vector
                          + 4 * 36;                // rho, one per class pair
  CHECK(model_section_bytes(ReductionKind::Pca, 138, 16, 200, 9) == pca);
  // Selection of 16: only those are computed and scaled, plus their indices.
  const std::size_t sel =
      52 + 4 * 16 + 2 * 16 + 4 * 16 + 4 * 9 + 2 * 200 * 16 + 2 * 200 * 8 + 4 * 36;
  CHECK(model_section_bytes(ReductionKind::Selection, 138, 16, 200, 9) == sel);
  // int16 tables are padded to 4 bytes: 3 dimensions of 7 vectors of 2 classes.
  CHECK(model_section_bytes(ReductionKind::Selection, 138, 3, 7, 2) ==
        52 + 4 * 3 + 8 + 4 * 3 + 4 * 2 + 44 + 16 + 4);
  const ClassifierCost c = classifier_cost(ReductionKind::Pca, 138, 16, 200, 9);
  CHECK(c.bytes == pca);
  CHECK(c.vector_dims() == 3200);
  CHECK(c.multiply_adds == 200 * 16 + 200 * 8 + 16 * 138);
  // kernel values, scaled features, SVM input, decision values, votes
  CHECK(c.workspace_bytes == 4 * 200 + 4 * 138 + 4 * 16 + 4 * 36 + 2 * 9);
}

TEST_CASE("cost: the most support vectors a budget holds") {
  for (std::uint64_t limit : {8192u, 16384u, 32768u}) {
    const auto b = budget(Kind::Bytes, limit);
    const std::size_t n = max_support_vectors(b, ReductionKind::Pca, 138, 16, 9);
    CHECK(model_section_bytes(ReductionKind::Pca, 138, 16, n, 9) <= limit);
    CHECK(model_section_bytes(ReductionKind::Pca, 138, 16, n + 1, 9) > limit);
  }
  CHECK(max_support_vectors(budget(Kind::VectorDims, 1000), ReductionKind::Pca, 138, 16, 9) == 62);
  // 4 KB cannot even hold the projection of 16 dimensions (5264 bytes without any vector).
  CHECK(max_support_vectors(budget(Kind::Bytes, 4096), ReductionKind::Pca, 138, 16, 9) == 0);
  CHECK(max_support_vectors(budget(Kind::Bytes, 4096), ReductionKind::Pca, 138, 6, 9) > 0);
  CHECK(within_budget(classifier_cost(ReductionKind::Pca, 138, 16, 62, 9),
                      budget(Kind::VectorDims, 1000)));
  CHECK_FALSE(within_budget(classifier_cost(ReductionKind::Pca, 138, 16, 63, 9),
                            budget(Kind::VectorDims, 1000)));
  CHECK(default_classifier_budget().kind == Kind::Bytes);
  CHECK(default_classifier_budget().limit == 16384);
}

TEST_CASE("budget: training meets byte budgets, and a smaller one costs less") {
  const TrainedClassifier big = train(budget(Kind::Bytes, 16384));
  const TrainedClassifier small = train(budget(Kind::Bytes, 4096));
  for (const TrainedClassifier* c : {&big, &small}) {
    CHECK(
        within_budget(c->cost, c == &big ? budget(Kind::Bytes, 16384) : budget(Kind::Bytes, 4096)));
    CHECK(c->cost.bytes == model_section_bytes(c->reduction.kind, c->cost.input_dims, c->cost.dims,
                                               c->svm.support_vectors(), c->svm.classes()));
    CHECK(c->cost.support_vectors == c->svm.support_vectors());
    CHECK(c->cost.dims == c->reduction.output_dims());
  }
  CHECK(small.cost.bytes < big.cost.bytes);
  CHECK(small.cost.support_vectors * small.cost.dims < big.cost.support_vectors * big.cost.dims);
  // An unbudgeted model on the same data keeps more.
  const TrainedClassifier free = train(budget(Kind::Unlimited, 0));
  CHECK(free.cost.support_vectors > big.cost.support_vectors);
}

TEST_CASE("budget: support vectors x dimensions") {
  const TrainedClassifier c = train(budget(Kind::VectorDims, 600));
  CHECK(c.cost.vector_dims() <= 600);
  CHECK(c.svm.classes() == 4);
}

TEST_CASE("budget: one too small for any model is refused") {
  CHECK_THROWS_AS(train(budget(Kind::Bytes, 200)), std::invalid_argument);
}

TEST_CASE("training is deterministic and reports its progress") {
  std::vector<Progress> seen;
  ClassifierSettings s;
  const TrainedClassifier a = train_classifier(training_set(), test::synthetic_class_names(), s,
                                               [&](const Progress& p) { seen.push_back(p); });
  const TrainedClassifier b = train_classifier(training_set(), test::synthetic_class_names(), s);
  CHECK(a.svm.sv == b.svm.sv);
  CHECK(a.svm.coef == b.svm.coef);
  CHECK(a.svm.rho == b.svm.rho);
  CHECK(a.c == b.c);
  CHECK(a.gamma == b.gamma);
  CHECK(a.switching.switch_frames == b.switching.switch_frames);
  CHECK(a.search.searched);
  CHECK(a.search.by_subject);
  CHECK(a.search.folds == 3);
  CHECK(a.search.grid.size() == s.c_grid.size() * s.gamma_grid.size());
  CHECK(a.search.switching_tuned);
  bool grid_done = false;
  for (const Progress& p : seen) {
    CHECK(p.done <= p.total);
    grid_done = grid_done || (p.stage == "grid search" && p.done == p.total);
  }
  CHECK(grid_done);
}
