// Fewer dimensions for a cheaper classifier (the cost budget, model_cost.h). Applied to the
// scaled features (feature_scaling.h); the runtime stores what `apply` needs.
//   Selection: keep `dims` of the input features, chosen by Fisher score (between-class over
//              within-class variance) and skipping any feature correlated above
//              kSelectionMaxCorrelation with one already kept. Only the kept features need
//              computing and scaling at run time.
//   Pca:       y = M (x - mean) / r: the `dims` principal directions of the scaled training
//              features, with one common factor r so that every training value lies in
//              [-1, 1] (relative variances, hence RBF distances, are kept).
//   None:      the scaled features as they are.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

enum class ReductionKind { None, Selection, Pca };
const char* reduction_kind_name(ReductionKind kind);

constexpr double kSelectionMaxCorrelation = 0.9;

struct DimensionReduction {
  ReductionKind kind = ReductionKind::None;
  std::size_t input_dims = 0;
  std::vector<int> selected;  // Selection: input feature indices, in output order
  Eigen::MatrixXd matrix;     // Pca: dims x input_dims
  Eigen::VectorXd offset;     // Pca: dims (= -matrix * mean)

  std::size_t output_dims() const;
  Eigen::VectorXd apply(const Eigen::VectorXd& scaled) const;
  Eigen::MatrixXd apply_rows(const Eigen::MatrixXd& scaled) const;
};

// `dims` is clamped to the input's dimensions. Selection needs the labels.
DimensionReduction fit_reduction(ReductionKind kind, std::size_t dims,
                                 const Eigen::MatrixXd& scaled, const std::vector<int>& labels);

}  // namespace puppet::trainer
