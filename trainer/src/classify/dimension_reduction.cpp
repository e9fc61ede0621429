#include "classify/dimension_reduction.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace puppet::trainer {

namespace {

Eigen::VectorXd fisher_scores(const Eigen::MatrixXd& x, const std::vector<int>& labels) {
  const Eigen::VectorXd mean = x.colwise().mean().transpose();
  std::map<int, std::vector<Eigen::Index>> rows_of;
  for (std::size_t r = 0; r < labels.size(); ++r)
    rows_of[labels[r]].push_back(static_cast<Eigen::Index>(r));
  Eigen::VectorXd between = Eigen::VectorXd::Zero(x.cols());
  Eigen::VectorXd within = Eigen::VectorXd::Zero(x.cols());
  for (const auto& [label, rows] : rows_of) {
    Eigen::VectorXd class_mean = Eigen::VectorXd::Zero(x.cols());
    for (Eigen::Index r : rows) class_mean += x.row(r).transpose();
    class_mean /= static_cast<double>(rows.size());
    between += static_cast<double>(rows.size()) * (class_mean - mean).array().square().matrix();
    for (Eigen::Index r : rows)
      within += (x.row(r).transpose() - class_mean).array().square().matrix();
  }
  Eigen::VectorXd score(x.cols());
  // A feature constant within every class but not across them separates them perfectly.
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    if (within(c) > 0) {
      score(c) = between(c) / within(c);
    } else {
      score(c) = between(c) > 0 ? std::numeric_limits<double>::infinity() : 0;
    }
  }
  return score;
}

DimensionReduction fit_selection(std::size_t dims, const Eigen::MatrixXd& x,
                                 const std::vector<int>& labels) {
  if (labels.size() != static_cast<std::size_t>(x.rows())) {
    throw std::invalid_argument("feature selection: one label per row needed");
  }
  const Eigen::VectorXd score = fisher_scores(x, labels);
  std::vector<int> order(static_cast<std::size_t>(x.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score(a) > score(b); });
  const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
  const Eigen::VectorXd norms = centred.colwise().norm().transpose();
  DimensionReduction out;
  out.kind = ReductionKind::Selection;
  out.input_dims = static_cast<std::size_t>(x.cols());
  for (int c : order) {
    if (out.selected.size() == dims) break;
    if (norms(c) == 0) continue;
    bool redundant = false;
    for (int k : out.selected) {
      const double corr = centred.col(c).dot(centred.col(k)) / (norms(c) * norms(k));
      if (std::fabs(corr) > kSelectionMaxCorrelation) redundant = true;
    }
    if (!redundant) out.selected.push_back(c);
  }
  // Too few uncorrelated features: fill up with the best remaining ones.
  for (int c : order) {
    if (out.selected.size() == dims) break;
    if (std::find(out.selected.begin(), out.selected.end(), c) == out.selected.end())
      out.selected.push_back(c);
  }
  return out;
}

DimensionReduction fit_pca(std::size_t dims, const Eigen::MatrixXd& x) {
  const Eigen::VectorXd mean = x.colwise().mean().transpose();
  const Eigen::MatrixXd centred = x.rowwise() - mean.transpose();
  const Eigen::MatrixXd cov =
      centred.transpose() * centred / std::max<double>(1, static_cast<double>(x.rows() - 1));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  if (eig.info() != Eigen::Success) throw std::runtime_error("pca: eigen decomposition failed");
  const Eigen::Index n = x.cols();
  const auto d = static_cast<Eigen::Index>(dims);
  DimensionReduction out;
  out.kind = ReductionKind::Pca;
  out.input_dims = static_cast<std::size_t>(n);
  // Eigenvalues ascend: the last d columns, largest first. Each direction's sign is fixed
  // (largest component positive) so results do not depend on the solver's choice.
  out.matrix.resize(d, n);
  for (Eigen::Index i = 0; i < d; ++i) {
    Eigen::VectorXd v = eig.eigenvectors().col(n - 1 - i);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v(big) < 0) v = -v;
    out.matrix.row(i) = v.transpose();
  }
  const Eigen::MatrixXd y = centred * out.matrix.transpose();
  const double r = y.rows() > 0 ? y.cwiseAbs().maxCoeff() : 1;
  if (r > 0) out.matrix /= r;
  out.offset = -out.matrix * mean;
  return out;
}

}  // namespace

const char* reduction_kind_name(ReductionKind kind) {
  switch (kind) {
    case ReductionKind::None:
      return "none";
    case ReductionKind::Selection:
      return "selection";
    case ReductionKind::Pca:
      return "pca";
  }
  return "?";
}

std::size_t DimensionReduction::output_dims() const {
  switch (kind) {
    case ReductionKind::None:
      return input_dims;
    case ReductionKind::Selection:
      return selected.size();
    case ReductionKind::Pca:
      return static_cast<std::size_t>(matrix.rows());
  }
  return 0;
}

Eigen::VectorXd DimensionReduction::apply(const Eigen::VectorXd& scaled) const {
  if (static_cast<std::size_t>(scaled.size()) != input_dims) {
    throw std::invalid_argument("reduction: " + std::to_string(scaled.size()) +
                                " features, expected " + std::to_string(input_dims));
  }
  switch (kind) {
    case ReductionKind::None:
      return scaled;
    case ReductionKind::Selection: {
      Eigen::VectorXd out(static_cast<Eigen::Index>(selected.size()));
      for (std::size_t i = 0; i < selected.size(); ++i)
        out(static_cast<Eigen::Index>(i)) = scaled(selected[i]);
      return out;
    }
    case ReductionKind::Pca:
      return matrix * scaled + offset;
  }
  return scaled;
}

Eigen::MatrixXd DimensionReduction::apply_rows(const Eigen::MatrixXd& scaled) const {
  switch (kind) {
    case ReductionKind::None:
      return scaled;
    case ReductionKind::Pca:
      return (scaled * matrix.transpose()).rowwise() + offset.transpose();
    case ReductionKind::Selection: {
      Eigen::MatrixXd out(scaled.rows(), static_cast<Eigen::Index>(selected.size()));
      for (std::size_t i = 0; i < selected.size(); ++i)
        out.col(static_cast<Eigen::Index>(i)) = scaled.col(selected[i]);
      return out;
    }
  }
  return scaled;
}

DimensionReduction fit_reduction(ReductionKind kind, std::size_t dims,
                                 const Eigen::MatrixXd& scaled, const std::vector<int>& labels) {
  dims = std::min(dims, static_cast<std::size_t>(scaled.cols()));
  switch (kind) {
    case ReductionKind::None: {
      DimensionReduction out;
      out.input_dims = static_cast<std::size_t>(scaled.cols());
      return out;
    }
    case ReductionKind::Selection:
      return fit_selection(dims, scaled, labels);
    case ReductionKind::Pca:
      return fit_pca(dims, scaled);
  }
  throw std::invalid_argument("reduction: unknown kind");
}

}  // namespace puppet::trainer
