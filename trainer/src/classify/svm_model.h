// A C-SVC model as plain data (what the runtime stores, before quantisation) and its
// training through libsvm. `predict` repeats svm_predict's one-vs-one evaluation exactly:
// for the class pairs (i, j), i < j in the model's class order,
//   dec(i, j) = sum over SVs s of class i: coef[j-1][s] K(x, s)
//             + sum over SVs s of class j: coef[i][s]   K(x, s)  - rho[p]
// a vote for i when dec > 0, else for j; the winner is the first class with the most votes.
// K is exp(-gamma |x - s|^2) (RBF) or x.s (linear).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

enum class KernelKind { Rbf, Linear };

struct SvmParams {
  KernelKind kernel = KernelKind::Rbf;
  double c = 1;
  double gamma = 1;           // RBF only
  bool class_weights = true;  // C of class k times n / (classes * n_k): unequal classes
  double tolerance = 1e-3;    // libsvm's eps
  double cache_mb = 64;
};

struct SvmModel {
  KernelKind kernel = KernelKind::Rbf;
  double gamma = 0;
  std::vector<int> labels;    // class index of each model class, libsvm's order
  std::vector<int> sv_count;  // support vectors per model class (nSV)
  Eigen::MatrixXd sv;         // support vectors x dims, grouped by model class
  Eigen::MatrixXd coef;       // (classes - 1) x support vectors
  std::vector<double> rho;    // classes * (classes - 1) / 2

  std::size_t classes() const { return labels.size(); }
  std::size_t support_vectors() const { return static_cast<std::size_t>(sv.rows()); }
  std::size_t dims() const { return static_cast<std::size_t>(sv.cols()); }
  // The winning class index; decision values in pair order (0,1), (0,2), ..., (1,2), ...
  // of the model's class order.
  int predict(const Eigen::VectorXd& x, std::vector<double>* decision_values = nullptr) const;
  // The decision value of model classes (a, b) oriented toward a (positive favours a).
  static double pair_value(const std::vector<double>& decision_values, std::size_t classes,
                           std::size_t a, std::size_t b);
};

// Index of the pair (i, j), i < j, among the classes * (classes - 1) / 2 pairs numbered row
// by row: (0,1), (0,2), ..., (0,k-1), (1,2), ... (libsvm's order of decision values).
inline std::size_t class_pair_index(std::size_t classes, std::size_t i, std::size_t j) {
  return i * (2 * classes - i - 1) / 2 + (j - i - 1);
}

// Trains on the rows of x with class indices y. At least one row needed; a single class gives
// a model that always answers it. libsvm prints nothing (its print function is silenced).
SvmModel train_svm(const Eigen::MatrixXd& x, const std::vector<int>& y, const SvmParams& params);

}  // namespace puppet::trainer
