#include "classify/svm_model.h"

#include <libsvm/svm.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace puppet::trainer {

namespace {

void silent(const char*) {}

void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function(&silent); });
}

struct ModelDeleter {
  void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};

// libsvm's dense input: every feature as a node (1-based index), then index -1.
struct Problem {
  std::vector<svm_node> nodes;
  std::vector<svm_node*> rows;
  std::vector<double> y;
  svm_problem problem{};

  Problem(const Eigen::MatrixXd& x, const std::vector<int>& labels) {
    const auto n = static_cast<std::size_t>(x.rows());
    const auto d = static_cast<std::size_t>(x.cols());
    nodes.resize(n * (d + 1));
    for (std::size_t r = 0; r < n; ++r) {
      svm_node* row = &nodes[r * (d + 1)];
      for (std::size_t c = 0; c < d; ++c) {
        row[c].index = static_cast<int>(c) + 1;
        row[c].value = x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
      }
      row[d].index = -1;
      rows.push_back(row);
      y.push_back(labels[r]);
    }
    problem.l = static_cast<int>(n);
    problem.y = y.data();
    problem.x = rows.data();
  }
};

SvmModel single_class_model(int label, Eigen::Index dims) {
  SvmModel m;
  m.labels = {label};
  m.sv_count = {0};
  m.sv.resize(0, dims);
  m.coef.resize(0, 0);
  return m;
}

SvmModel copy_model(const svm_model& lib, KernelKind kernel, Eigen::Index dims) {
  SvmModel m;
  m.kernel = kernel;
  m.gamma = lib.param.gamma;
  const int k = lib.nr_class;
  const int l = lib.l;
  m.labels.assign(lib.label, lib.label + k);
  m.sv_count.assign(lib.nSV, lib.nSV + k);
  m.sv = Eigen::MatrixXd::Zero(l, dims);
  for (int s = 0; s < l; ++s) {
    for (const svm_node* node = lib.SV[s]; node->index != -1; ++node)
      m.sv(s, node->index - 1) = node->value;
  }
  m.coef.resize(k - 1, l);
  for (int i = 0; i < k - 1; ++i) {
    for (int s = 0; s < l; ++s) m.coef(i, s) = lib.sv_coef[i][s];
  }
  m.rho.assign(lib.rho, lib.rho + k * (k - 1) / 2);
  return m;
}

}  // namespace

SvmModel train_svm(const Eigen::MatrixXd& x, const std::vector<int>& y, const SvmParams& params) {
  if (x.rows() == 0 || y.size() != static_cast<std::size_t>(x.rows())) {
    throw std::invalid_argument("svm: need one label per row and at least one row");
  }
  std::map<int, std::size_t> count;
  for (int label : y) ++count[label];
  if (count.size() == 1) return single_class_model(y.front(), x.cols());
  silence_libsvm();
  Problem problem(x, y);
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = params.kernel == KernelKind::Rbf ? RBF : LINEAR;
  p.gamma = params.gamma;
  p.cache_size = params.cache_mb;
  p.eps = params.tolerance;
  p.C = params.c;
  p.shrinking = 1;
  p.probability = 0;
  std::vector<int> weight_label;
  std::vector<double> weight;
  if (params.class_weights) {
    for (const auto& [label, n] : count) {
      weight_label.push_back(label);
      weight.push_back(static_cast<double>(y.size()) /
                       (static_cast<double>(count.size()) * static_cast<double>(n)));
    }
  }
  p.nr_weight = static_cast<int>(weight.size());
  p.weight_label = weight_label.empty() ? nullptr : weight_label.data();
  p.weight = weight.empty() ? nullptr : weight.data();
  if (const char* error = svm_check_parameter(&problem.problem, &p)) {
    throw std::invalid_argument(std::string("svm: ") + error);
  }
  std::unique_ptr<svm_model, ModelDeleter> lib(svm_train(&problem.problem, &p));
  return copy_model(*lib, params.kernel, x.cols());
}

int SvmModel::predict(const Eigen::VectorXd& x, std::vector<double>* decision_values) const {
  const std::size_t k = classes();
  if (k == 0) throw std::logic_error("svm: empty model");
  if (decision_values) decision_values->clear();
  if (k == 1) return labels[0];
  const Eigen::Index l = sv.rows();
  Eigen::VectorXd kvalue(l);
  for (Eigen::Index s = 0; s < l; ++s) {
    if (kernel == KernelKind::Rbf) {
      kvalue(s) = std::exp(-gamma * (sv.row(s).transpose() - x).squaredNorm());
    } else {
      kvalue(s) = sv.row(s).dot(x);
    }
  }
  std::vector<Eigen::Index> start(k, 0);
  for (std::size_t i = 1; i < k; ++i) start[i] = start[i - 1] + sv_count[i - 1];
  std::vector<int> votes(k, 0);
  std::size_t p = 0;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j, ++p) {
      double sum = 0;
      for (Eigen::Index s = 0; s < sv_count[i]; ++s) {
        sum += coef(static_cast<Eigen::Index>(j - 1), start[i] + s) * kvalue(start[i] + s);
      }
      for (Eigen::Index s = 0; s < sv_count[j]; ++s) {
        sum += coef(static_cast<Eigen::Index>(i), start[j] + s) * kvalue(start[j] + s);
      }
      sum -= rho[p];
      if (decision_values) decision_values->push_back(sum);
      ++votes[sum > 0 ? i : j];
    }
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < k; ++i) {
    if (votes[i] > votes[best]) best = i;
  }
  return labels[best];
}

double SvmModel::pair_value(const std::vector<double>& decision_values, std::size_t classes,
                            std::size_t a, std::size_t b) {
  if (a == b) return 0;
  const std::size_t i = a < b ? a : b;
  const std::size_t j = a < b ? b : a;
  const double v = decision_values.at(class_pair_index(classes, i, j));
  return a < b ? v : -v;
}

}  // namespace puppet::trainer
