// The plain SVM model (classify/svm_model.h) answers as libsvm's svm_predict does on the
// same model, decision values and all; the switching rule behaves as documented.
#include <libsvm/svm.h>

#include <catch2/catch.hpp>
#include <random>

#include "classify/classifier.h"
#include "classify/svm_model.h"
#include "classify/switching.h"
#include "classify_fixtures.h"

using namespace puppet;
using namespace puppet::trainer;

namespace {

// Three classes of 2-D points around three centres, noisy enough to overlap.
void blobs(Eigen::MatrixXd& x, std::vector<int>& y, int per_class, unsigned seed) {
  std::mt19937 rng(seed);
  auto u = [&] { return static_cast<double>(rng()) / 4294967296.0 - 0.5; };
  const double centres[3][2] = {{-0.5, -0.4}, {0.5, -0.3}, {0.0, 0.6}};
  x.resize(3 * per_class, 2);
  y.clear();
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < per_class; ++i) {
      x.row(c * per_class + i) << centres[c][0] + 1.2 * u(), centres[c][1] + 1.2 * u();
      y.push_back(c == 1 ? 7 : c);  // class indices need not be 0..k-1 or in order
    }
  }
}

// libsvm's own model struct over our plain copy, for svm_predict.
struct LibsvmView {
  std::vector<std::vector<svm_node>> nodes;
  std::vector<svm_node*> sv;
  std::vector<std::vector<double>> coef_rows;
  std::vector<double*> coef;
  std::vector<double> rho;
  std::vector<int> label, nsv;
  svm_model model{};

  explicit LibsvmView(const SvmModel& m) {
    for (Eigen::Index s = 0; s < m.sv.rows(); ++s) {
      std::vector<svm_node> row;
      for (Eigen::Index c = 0; c < m.sv.cols(); ++c)
        row.push_back({static_cast<int>(c) + 1, m.sv(s, c)});
      row.push_back({-1, 0});
      nodes.push_back(row);
    }
    for (auto& row : nodes) sv.push_back(row.data());
    for (Eigen::Index i = 0; i < m.coef.rows(); ++i) {
      std::vector<double> row;
      for (Eigen::Index s = 0; s < m.coef.cols(); ++s) row.push_back(m.coef(i, s));
      coef_rows.push_back(row);
    }
    for (auto& row : coef_rows) coef.push_back(row.data());
    rho = m.rho;
    label = m.labels;
    nsv = m.sv_count;
    model.param.svm_type = C_SVC;
    model.param.kernel_type = m.kernel == KernelKind::Rbf ? RBF : LINEAR;
    model.param.gamma = m.gamma;
    model.nr_class = static_cast<int>(m.classes());
    model.l = static_cast<int>(m.support_vectors());
    model.SV = sv.data();
    model.sv_coef = coef.data();
    model.rho = rho.data();
    model.label = label.data();
    model.nSV = nsv.data();
  }

  double predict(const Eigen::VectorXd& x, std::vector<double>& values) {
    std::vector<svm_node> q;
    for (Eigen::Index c = 0; c < x.size(); ++c) q.push_back({static_cast<int>(c) + 1, x(c)});
    q.push_back({-1, 0});
    values.assign(rho.size(), 0);
    svm_predict_values(&model, q.data(), values.data());
    return svm_predict(&model, q.data());
  }
};

void check_agreement(const SvmModel& m, const Eigen::MatrixXd& queries) {
  LibsvmView lib(m);
  for (Eigen::Index r = 0; r < queries.rows(); ++r) {
    const Eigen::VectorXd q = queries.row(r).transpose();
    std::vector<double> ours, theirs;
    const int label = m.predict(q, &ours);
    const double expected = lib.predict(q, theirs);
    REQUIRE(label == static_cast<int>(expected));
    REQUIRE(ours.size() == theirs.size());
    for (std::size_t p = 0; p < ours.size(); ++p)
      REQUIRE(ours[p] == Approx(theirs[p]).margin(1e-12));
  }
}

}  // namespace

TEST_CASE("svm: predict agrees with svm_predict, RBF and linear") {
  Eigen::MatrixXd x, queries;
  std::vector<int> y, unused;
  blobs(x, y, 40, 1);
  blobs(queries, unused, 100, 2);
  for (KernelKind kernel : {KernelKind::Rbf, KernelKind::Linear}) {
    SvmParams p;
    p.kernel = kernel;
    p.c = 4;
    p.gamma = 2;
    const SvmModel m = train_svm(x, y, p);
    REQUIRE(m.classes() == 3);
    REQUIRE(m.support_vectors() > 3);
    CHECK(m.coef.rows() == 2);
    CHECK(m.rho.size() == 3);
    check_agreement(m, queries);
  }
}

TEST_CASE("svm: a trained classifier's decisions agree with svm_predict on its own inputs") {
  const auto set = test::synthetic_training_set(3, 1, 60, 10, 5);
  ClassifierSettings s;
  s.c = 4;
  s.gamma_grid = {1};
  s.switch_frames = 3;
  s.rejection_margin = 0.1;
  const TrainedClassifier clf = train_classifier(set, test::synthetic_class_names(), s);
  const FeatureTable table = build_feature_table(set, s.features);
  Eigen::MatrixXd inputs(static_cast<Eigen::Index>(table.rows()),
                         static_cast<Eigen::Index>(clf.cost.dims));
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const Eigen::VectorXd raw = table.x.row(static_cast<Eigen::Index>(r)).transpose();
    inputs.row(static_cast<Eigen::Index>(r)) =
        clf.svm_input(std::vector<double>(raw.data(), raw.data() + raw.size())).transpose();
  }
  check_agreement(clf.svm, inputs);
}

TEST_CASE("svm: pair values are read in libsvm's order, oriented") {
  const std::vector<double> dec = {1, 2, 3,
                                   4, 5, 6};  // 4 classes: (0,1) (0,2) (0,3) (1,2) (1,3) (2,3)
  CHECK(SvmModel::pair_value(dec, 4, 0, 3) == 3);
  CHECK(SvmModel::pair_value(dec, 4, 3, 0) == -3);
  CHECK(SvmModel::pair_value(dec, 4, 1, 2) == 4);
  CHECK(SvmModel::pair_value(dec, 4, 3, 2) == -6);
  CHECK(class_pair_index(4, 2, 3) == 5);
}

TEST_CASE("switching: a class must win N frames in a row, and lead the current one by the margin") {
  const std::size_t k = 3;
  auto frame = [&](int winner, double lead_over_0) {
    FrameDecision f;
    f.has_body = true;
    f.winner = winner;
    f.pair_values.assign(k * (k - 1) / 2, 0.0);
    // pairs (0,1) (0,2) (1,2); the winner leads class 0 by lead_over_0
    if (winner == 1) f.pair_values[0] = -lead_over_0;
    if (winner == 2) f.pair_values[1] = -lead_over_0;
    return f;
  };
  ClassSwitch s({3, 0.5}, k, 0);
  CHECK(s.step(frame(1, 1.0)) == 0);
  CHECK(s.step(frame(1, 1.0)) == 0);
  CHECK(s.step(frame(1, 1.0)) == 1);  // third win in a row
  ClassSwitch t({2, 0.5}, k, 0);
  CHECK(t.step(frame(2, 1.0)) == 0);
  CHECK(t.step(frame(2, 0.2)) == 0);  // unsure: counts as the current class, run broken
  CHECK(t.step(frame(2, 1.0)) == 0);
  CHECK(t.step(frame(1, 1.0)) == 0);  // another challenger restarts the count
  CHECK(t.step(frame(1, 1.0)) == 1);
  FrameDecision lost;
  CHECK(t.step(lost) == 1);  // no body: hold
  ClassSwitch none({1, 0.5}, k, -1);
  CHECK(none.step(frame(2, 0.0)) == 2);  // nothing current yet: any winner leads
}
